#!/usr/bin/env python3
"""The Python package's speed next to the C++ in one run (docs/python.md, "Speed").

Rows (medians of --repetitions, alternating the C++ and the Python measurement so that a busy machine slows
both alike):
  step loop        time per step of `sim.step(1); sim.state` on flat.world against BM_SimStepLoopFlat (C++:
                   Simulation::step + copying the state), and their ratio (target <= 1.3)
  step call        the per-call cost of Simulator.step (step(0): the call, its argument, the GIL release)
  state read       the per-call cost of Simulator.state (a RoverState copy) and of one array of it
  batched FK       paper-arm configurations per second of fk_batch on 1,000,000 configurations
                   (when the kinematics bindings have it; target >= 10 million)
  gym step         env steps per second of mobmanip/DriveRough-v0 (10 physics steps each; target >= 2,000)
  import           time of `python -c "import mobmanip"` less the interpreter's start (target < 300 ms)

usage: benchmark/bench_python.py MOBMANIP_BENCH [--repetitions N] [--json FILE]
"""

import argparse
import json
import statistics
import subprocess
import sys
import time

import numpy as np

import mobmanip


def cpp_step_loop_us(bench):
    out = subprocess.run([bench, "--benchmark_filter=^BM_SimStepLoopFlat",
                          "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
    row = json.loads(out)["benchmarks"][0]
    return row["real_time"] if row["time_unit"] == "us" else row["real_time"] * {"ns": 1e-3, "ms": 1e3}[row["time_unit"]]


def per_call_us(fn, n):
    t = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t) / n * 1e6


def python_step_loop_us(steps=30000):
    sim = mobmanip.Simulator("flat", controller=None)
    sim.set_command(wheel_rate=np.full(6, 2.0))
    sim.step(200)
    x = 0.0
    t = time.perf_counter()
    for _ in range(steps):
        sim.step(1)
        x += sim.state.position[0]
    return (time.perf_counter() - t) / steps * 1e6


def call_overheads_us(n=200000):
    sim = mobmanip.Simulator("flat", controller=None)
    return {"step(0)": per_call_us(lambda: sim.step(0), n), "state": per_call_us(lambda: sim.state, n),
            "state.position": per_call_us(lambda: sim.state.position, n)}


def fk_batch_rate(n=1_000_000):
    if not hasattr(mobmanip, "fk_batch"):
        return None
    arm = mobmanip.PaperArm()
    q = np.random.default_rng(1).uniform(-2.6, 2.6, size=(n, 5))
    mobmanip.fk_batch(arm, q[:1000])
    t = time.perf_counter()
    mobmanip.fk_batch(arm, q)
    return n / (time.perf_counter() - t)


def gym_step_rate(steps=2000):
    try:
        import gymnasium
    except ImportError:
        return None
    env_id = "mobmanip/DriveRough-v0"
    if env_id not in gymnasium.registry:
        return None
    env = gymnasium.make(env_id).unwrapped
    env.reset(seed=1)
    action = np.array([0.5, 0.0], dtype=np.float32)
    done = 0
    t = time.perf_counter()
    while done < steps:
        _, _, terminated, truncated, _ = env.step(action)
        done += 1
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - t)


def import_ms():
    def start(code):
        t = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True)
        return time.perf_counter() - t
    return 1e3 * (start("import mobmanip") - start("pass"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bench", help="the mobmanip_bench binary of the same build (for the C++ row)")
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--json", help="write the medians here as JSON")
    args = parser.parse_args()
    rows = {k: [] for k in ("cpp_step_us", "py_step_us", "step0_us", "state_us", "state_position_us", "fk_rate",
                            "gym_rate", "import_ms")}
    for _ in range(args.repetitions):
        rows["cpp_step_us"].append(cpp_step_loop_us(args.bench))
        rows["py_step_us"].append(python_step_loop_us())
        over = call_overheads_us()
        rows["step0_us"].append(over["step(0)"])
        rows["state_us"].append(over["state"])
        rows["state_position_us"].append(over["state.position"])
        rows["fk_rate"].append(fk_batch_rate())
        rows["gym_rate"].append(gym_step_rate())
        rows["import_ms"].append(import_ms())
    med = {k: (statistics.median(v) if all(x is not None for x in v) else None) for k, v in rows.items()}
    ratio = med["py_step_us"] / med["cpp_step_us"]
    print("| measurement | median of %d | target |" % args.repetitions)
    print("| --- | --- | --- |")
    print("| C++ step loop (BM_SimStepLoopFlat) | %.2f us per step | |" % med["cpp_step_us"])
    print("| Python step loop (step(1) + state) | %.2f us per step, %.3fx C++ | <= 1.3x |" % (med["py_step_us"], ratio))
    print("| Simulator.step call overhead (step(0)) | %.3f us | <= 3 us |" % med["step0_us"])
    print("| Simulator.state read | %.3f us (state.position %.3f us) | <= 3 us |" % (med["state_us"],
                                                                                  med["state_position_us"]))
    if med["fk_rate"] is not None:
        print("| fk_batch, 1,000,000 paper-arm configurations | %.1f million per s | >= 10 million |" % (med["fk_rate"] / 1e6))
    if med["gym_rate"] is not None:
        print("| DriveRough-v0 env step (10 physics steps) | %.0f per s | >= 2,000 |" % med["gym_rate"])
    print("| import mobmanip (less the interpreter's start) | %.0f ms | < 300 ms |" % med["import_ms"])
    if args.json:
        med["step_loop_ratio"] = ratio
        with open(args.json, "w") as f:
            json.dump(med, f, indent=1)


if __name__ == "__main__":
    main()
