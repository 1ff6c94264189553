#!/usr/bin/env python3
"""Experiment 1, obstacle climbing: the highest single step the rover climbs, as a ratio of the wheel
diameter, against cruise speed and wheel radius, and where it tips over instead.

World: worlds/stairs.world cut down to one step (0.8 m ahead, a 4 m top) and a goal 2.6 m ahead, where
all six wheels are on top. Grid: speed x wheel_radius x step_height (rover_sim --set keys), one seed
(nothing in this world is random). A run that reaches the goal climbed the step.

usage: scripts/experiments/climbing.py [--jobs N]      (ROVER_SIM=path/to/rover_sim)
"""

import collections
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

SPEEDS = [0.1, 0.2, 0.4, 0.7]
RADII = [0.075, 0.1, 0.125, 0.15]
STEPS = "0.06:0.54:0.04"
COLOURS = {"completed": "tab:green", "stuck": "tab:orange", "tipped_over": "tab:red", "timeout": "tab:gray",
           "diverged": "black", "": "magenta"}


def main():
    args, out = common.start(__doc__, "climbing")
    world = common.one_step_world(out)
    rows = common.run_sweep(out, ["--world", world, "--duration", "40", "--quiet",
                                  "--param", "speed=" + ",".join(map(str, SPEEDS)),
                                  "--param", "wheel_radius=" + ",".join(map(str, RADII)),
                                  "--range", "step_height=" + STEPS], jobs=args.jobs, allow_failures=True)
    plot(rows)


def plot(rows):
    plt = common.pyplot()
    by = collections.defaultdict(list)
    for r in rows:
        by[(float(r["speed"]), float(r["wheel_radius"]))].append((float(r["step_height"]), r["outcome"]))
    print("\nspeed  radius  every step up to (m, /D)  highest climbed (m, /D)  first failure  lowest tip-over")
    best, reliable, tip = {}, {}, {}
    for (v, rad), runs in sorted(by.items()):
        runs.sort()
        climbed = [h for h, o in runs if o == "completed"]
        failed = [(h, o) for h, o in runs if o != "completed"]
        tipped = [h for h, o in runs if o == "tipped_over"]
        best[(v, rad)] = max(climbed) if climbed else 0.0
        reliable[(v, rad)] = max([h for h, _ in runs if h < failed[0][0]] if failed else climbed, default=0.0)
        tip[(v, rad)] = min(tipped) if tipped else None
        print("%5.2f  %6.3f  %12.2f m  %4.2f  %13.2f m  %4.2f  %18s  %s" % (
            v, rad, reliable[(v, rad)], reliable[(v, rad)] / (2 * rad), best[(v, rad)], best[(v, rad)] / (2 * rad),
            "%.2f m %s" % failed[0] if failed else "none", "%.2f m" % tip[(v, rad)] if tipped else "none"))

    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for rad in RADII:
        ratio = [reliable[(v, rad)] / (2 * rad) for v in SPEEDS]
        line, = ax[0].plot(SPEEDS, ratio, "o-", label="r = %.3f m (D = %.2f m)" % (rad, 2 * rad))
        sporadic = [(v, best[(v, rad)] / (2 * rad)) for v in SPEEDS if best[(v, rad)] > reliable[(v, rad)]]
        if sporadic:
            ax[0].plot(*zip(*sporadic), "o", color=line.get_color(), markerfacecolor="none", markersize=8)
        tips = [(v, tip[(v, rad)] / (2 * rad)) for v in SPEEDS if tip[(v, rad)] is not None]
        if tips:
            ax[0].plot(*zip(*tips), "x", color=line.get_color(), markersize=9, markeredgewidth=2)
        ax[1].plot(SPEEDS, [reliable[(v, rad)] for v in SPEEDS], "o-", color=line.get_color(),
                   markersize=9 - 1.5 * RADII.index(rad), label="r = %.3f m" % rad)
    ax[0].plot([], [], "kx", markersize=9, markeredgewidth=2, label="lowest step that tipped it over")
    ax[0].plot([], [], "ko", markerfacecolor="none", markersize=8, label="a higher step climbed after a failure")
    ax[0].set_xlabel("cruise speed (m/s)")
    ax[0].set_ylabel("step height / wheel diameter (-)")
    ax[0].set_title("Highest step with every lower step climbed")
    ax[0].legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    ax[1].set_xlabel("cruise speed (m/s)")
    ax[1].set_ylabel("step height (m)")
    ax[1].set_title("The same in metres (grid step 0.04 m)")
    ax[1].legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=4)
    ax[1].axhline(0.32, color="k", linestyle=":", linewidth=1)
    ax[1].text(SPEEDS[0], 0.325, "body underside at spawn (0.32 m for r = 0.1 m)", fontsize=8)
    common.save(fig, "climbing_highest_step.png")

    fig, axes = plt.subplots(1, len(RADII), figsize=(13, 3.8), sharey=True)
    for ax_i, rad in zip(axes, RADII):
        for v in SPEEDS:
            for h, o in by[(v, rad)]:
                ax_i.scatter(v, h / (2 * rad), color=COLOURS.get(o, "magenta"), s=30)
        ax_i.set_title("wheel radius %.3f m" % rad)
        ax_i.set_xlabel("cruise speed (m/s)")
        ax_i.set_xticks(SPEEDS)
    axes[0].set_ylabel("step height / wheel diameter (-)")
    seen = sorted({r["outcome"] for r in rows})
    for o in seen:
        axes[-1].scatter([], [], color=COLOURS.get(o, "magenta"), label=o or "failed run")
    axes[-1].legend(fontsize=8, loc="upper right")
    fig.suptitle("Outcome of every run: climbed (completed), stuck at the step, or tipped over")
    common.save(fig, "climbing_outcomes.png")


if __name__ == "__main__":
    main()
