#!/usr/bin/env python3
"""Step climbing on rigid ground against wheel friction (docs/validation.md, "Climbing and friction"):
climbing.py's one-step course (worlds/stairs.world cut to one step 0.8 m ahead, a goal 2.6 m ahead) with
the paper rover at 0.2 m/s, wheel friction (--set friction: along and across the wheel alike) 0.4 .. 1.0,
step height 0.06 .. 0.42 m. The climbing sweeps elsewhere use the worlds' friction of 1.0-1.1.

usage: scripts/experiments/climbing_friction.py [--jobs N]      (ROVER_SIM=path/to/rover_sim)
"""

import collections
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

FRICTIONS = [0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
STEPS = "0.06:0.42:0.04"
RADIUS = 0.1  # m, the paper rover's wheels


def main():
    args, out = common.start(__doc__, "climbing_friction")
    world = common.one_step_world(out)
    rows = common.run_sweep(out, ["--world", world, "--duration", "40", "--quiet", "--set", "speed=0.2",
                                  "--param", "friction=" + ",".join(map(str, FRICTIONS)),
                                  "--range", "step_height=" + STEPS], jobs=args.jobs, allow_failures=True)
    by = collections.defaultdict(list)
    for r in rows:
        by[float(r["friction"])].append((float(r["step_height"]), r["outcome"]))
    print("\n| wheel friction | every step up to | highest climbed | first failure |")
    print("|---|---|---|---|")
    reliable = {}
    for mu, runs in sorted(by.items()):
        runs.sort()
        climbed = [h for h, o in runs if o == "completed"]
        failed = [(h, o) for h, o in runs if o != "completed"]
        reliable[mu] = max([h for h, _ in runs if h < failed[0][0]] if failed else climbed, default=0.0)
        print("| %.1f | %.2f m (%.1f r) | %s | %s |" % (
            mu, reliable[mu], reliable[mu] / RADIUS, "%.2f m" % max(climbed) if climbed else "none",
            "%.2f m %s" % failed[0] if failed else "none"))
    plt = common.pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(sorted(reliable), [reliable[mu] / RADIUS for mu in sorted(reliable)], "o-")
    ax.axhline(1.0, color="k", linestyle=":", linewidth=1)
    ax.text(0.41, 1.05, "one wheel radius", fontsize=8)
    ax.set_xlabel("wheel friction coefficient")
    ax.set_ylabel("highest step climbed (every lower one too) / r")
    common.save(fig, "climbing_friction.png", "Paper rover, rigid step, 0.2 m/s")


if __name__ == "__main__":
    main()
