#!/usr/bin/env python3
"""Benchmark of scripts/sweep.py itself: runs per minute on this machine for the same grid with --jobs 1,
2 (and 4, more processes than cores), each from scratch (--force).

Grid: flat.world, 20 s simulated, speed 0.1..0.4 x friction 0.8, 1.0, 1.2 x seeds 1, 2 = 24 runs.

usage: scripts/experiments/sweep_benchmark.py [--jobs-list 1,2,4]      (ROVER_SIM=path/to/rover_sim)
"""

import argparse
import os
import resource
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

GRID = ["--world", "flat.world", "--duration", "20", "--param", "speed=0.1,0.2,0.3,0.4",
        "--param", "friction=0.8,1.0,1.2", "--seeds", "1,2", "--quiet", "--force"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs-list", default="1,2,4")
    ap.add_argument("--repeat", type=int, default=3, help="rounds; the job counts alternate within each round")
    args = ap.parse_args()
    out = common.out_dir("sweep_benchmark")
    jobs_list = [int(j) for j in args.jobs_list.split(",")]
    print("machine: %d cores (os.cpu_count), load average before: %.2f %.2f %.2f"
          % ((os.cpu_count(),) + os.getloadavg()))
    rates = {j: [] for j in jobs_list}
    cpu_per_run = []
    for rnd in range(args.repeat):
        for jobs in jobs_list:
            run_dir = os.path.join(out, "jobs%d" % jobs)
            cmd = [sys.executable, common.SWEEP, "--rover-sim", common.rover_sim(), "--out", run_dir,
                   "--jobs", str(jobs)] + GRID
            load = os.getloadavg()[0]
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            start = time.monotonic()
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            wall = time.monotonic() - start
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            rows = common.read_csv(os.path.join(run_dir, "results.csv"))
            assert all(r["status"] == "ok" for r in rows)
            rtf = statistics.fmean(float(r["real_time_factor"]) for r in rows)
            rates[jobs].append(len(rows) / wall * 60.0)
            cpu_per_run.append(cpu / len(rows))
            print("round %d --jobs %d: %d runs in %5.1f s = %6.1f runs/min; %.2f CPU s per run (sweep.py and "
                  "rover_sim); mean real-time factor %5.1f; 1-min load average before %.2f" % (
                      rnd + 1, jobs, len(rows), wall, rates[jobs][-1], cpu / len(rows), rtf, load))
    print("\nmedian runs/min: " + ", ".join("--jobs %d %.1f (range %.1f-%.1f)"
                                           % (j, statistics.median(r), min(r), max(r)) for j, r in rates.items()))
    cpu = statistics.median(cpu_per_run)
    print("CPU time per run: median %.2f s, so one idle core does %.0f runs/min of this grid" % (cpu, 60.0 / cpu))
    base = statistics.median(rates[jobs_list[0]])
    for jobs in jobs_list[1:]:
        rate = statistics.median(rates[jobs])
        print("speed-up of --jobs %d over --jobs %d: %.2f x" % (jobs, jobs_list[0], rate / base))


if __name__ == "__main__":
    main()
