#!/usr/bin/env python3
"""Experiment 8, structural loads: the peak loads of a run (the summary's `loads`, docs/simulator.md,
Loads) against the height of a step climbed at 0.2 m/s and against the cruise speed over rocks.

Worlds: climbing.py's one-step course (step heights 0.05-0.30 m at 0.2 m/s) and worlds/rocks.world at
0.1-0.8 m/s over three rock fields (seeds). Plotted: the largest wheel motor torque and wheel normal force,
the rocker and bogie pivots' reaction forces, and the torque of the arm's shoulder (arm joint 2, whose
motor holds the arm against gravity and the bumps); a run's peaks are taken from 0.5 s on (the spawn drop excluded).

usage: scripts/experiments/loads.py [--jobs N]      (ROVER_SIM=path/to/rover_sim)
"""

import collections
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

STEPS = "0.05:0.30:0.05"
STEP_SPEED = 0.2
SPEEDS = [0.1, 0.2, 0.3, 0.4, 0.6, 0.8]
SEEDS = "1:3"
# (summary column, label, unit) of each panel
PANELS = [("loads_max_motor_torque_nm", "wheel motor torque", "N m"),
          ("loads_max_normal_force_n", "wheel normal force", "N"),
          ("pivot_force_n", "rocker / bogie pivot force", "N"),
          ("loads_arm_2_max_torque_nm", "arm joint 2 (shoulder) torque", "N m")]


def with_pivots(rows):
    """Adds pivot_force_n: the largest reaction force at the four rocker and bogie pivots."""
    for r in rows:
        keys = ["loads_%s_%s_max_force_n" % (part, side) for part in ("rocker", "bogie") for side in ("left", "right")]
        values = [common.num(r, k) for k in keys]
        r["pivot_force_n"] = max(values) if values else float("nan")
    return rows


def main():
    args, out = common.start(__doc__, "loads")
    world = common.one_step_world(out)
    steps = common.run_sweep(os.path.join(out, "step"),
                             ["--world", world, "--duration", "30", "--quiet", "--set", "speed=%g" % STEP_SPEED,
                              "--range", "step_height=" + STEPS], jobs=args.jobs, allow_failures=True)
    rocks = common.run_sweep(os.path.join(out, "rocks"),
                             ["--world", os.path.join(common.REPO, "worlds", "rocks.world"), "--duration", "150", "--quiet", "--seeds", SEEDS,
                              "--param", "speed=" + ",".join(map(str, SPEEDS))], jobs=args.jobs, allow_failures=True)
    plot(with_pivots(steps), with_pivots(rocks))


def by_value(rows, key):
    """{value of key: [rows]} over the runs that ran (an error row has no loads)."""
    groups = collections.defaultdict(list)
    for r in rows:
        if r.get("loads_max_normal_force_n", "") != "":
            groups[float(r[key])].append(r)
    return dict(sorted(groups.items()))


def print_table(title, groups, key_label):
    print("\n" + title)
    print("%-10s %-12s " % (key_label, "outcome") + " ".join("%14s" % p[1][:14] for p in PANELS))
    for value, runs in groups.items():
        outcomes = ",".join(sorted({r["outcome"] for r in runs}))
        cells = " ".join("%14.1f" % statistics.median(common.num(r, p[0]) for r in runs) for p in PANELS)
        print("%-10.2f %-12s %s" % (value, outcomes, cells))


def plot(steps, rocks):
    plt = common.pyplot()
    step_groups, speed_groups = by_value(steps, "step_height"), by_value(rocks, "speed")
    print_table("one step at %.1f m/s: peaks by step height (m)" % STEP_SPEED, step_groups, "step (m)")
    print_table("rocks.world: medians over seeds %s by speed (m/s)" % SEEDS, speed_groups, "speed")
    fig, axes = plt.subplots(2, len(PANELS), figsize=(4.0 * len(PANELS), 7.2))
    for col, (key, label, unit) in enumerate(PANELS):
        for row, (groups, xlabel, colour) in enumerate(
                [(step_groups, "step height (m), at %.1f m/s" % STEP_SPEED, "tab:blue"),
                 (speed_groups, "cruise speed (m/s), rocks.world", "tab:red")]):
            ax = axes[row][col]
            xs = list(groups)
            for x, runs in groups.items():  # every run, the failed ones as crosses
                for r in runs:
                    ax.plot(x, common.num(r, key), "x" if r["outcome"] != "completed" else ".",
                            color=colour, alpha=0.5)
            ax.plot(xs, [statistics.median(common.num(r, key) for r in groups[x]) for x in xs], "o-",
                    color=colour, label="median")
            if key == "loads_max_normal_force_n":
                ax.axhline(static_wheel_load(), color="gray", linestyle="--", label="standing: m g / 6")
            if key == "loads_max_motor_torque_nm":
                ax.axhline(stall_torque(), color="gray", linestyle=":", label="stall torque (URDF effort)")
            ax.set_xlabel(xlabel)
            ax.set_ylabel("%s (%s)" % (label, unit))
            ax.set_ylim(bottom=0)
            ax.grid(alpha=0.3)
            if col < 2:
                ax.legend(fontsize=8)
    common.save(fig, "loads.png", "Peak loads of a run: against step height (top) and speed over rocks (bottom)"
                                  "; crosses: runs that did not complete")


def rover_urdf():
    import xml.etree.ElementTree as ET
    return ET.parse(os.path.join(common.REPO, "urdf", "rover.urdf"))


def static_wheel_load():
    """The standing rover's load on one wheel if the six shared it evenly: m g / 6 (the URDF's mass)."""
    return sum(float(m.get("value")) for m in rover_urdf().iter("mass")) * 9.81 / 6.0


def stall_torque():
    """The drive motors' stall torque: wheel_1_joint's effort limit in the URDF."""
    joint = next(j for j in rover_urdf().iter("joint") if j.get("name") == "wheel_1_joint")
    return float(joint.find("limit").get("effort"))


if __name__ == "__main__":
    main()
