#!/usr/bin/env python3
"""Soft soil: the steepest dry-sand slope the paper rover climbs, and its slip there, against wheel radius
and wheel width (docs/validation.md, "Slopes of sand"). The rovers are generated from the paper preset
with the sweep's gen.wheel.radius / gen.wheel.width keys; each drives 2 m straight up a slope (gravity
tilted, --set slope_deg) of sand (worlds/sand.world's soil over the whole course) at 0.1 m/s. A run that
makes less than 5 cm of progress in 8 s is stuck. The slip is the summary's soil mean_slip: the mean over
the run of the driven wheels' slip on the soil.

usage: scripts/experiments/soil_slope.py [--jobs N] [--soil NAME]      (ROVER_SIM=path/to/rover_sim)
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

RADII = [0.08, 0.10, 0.125]  # m (the steering plate of the paper layout sits 0.14 m above the axle)
WIDTHS = [0.05, 0.075, 0.10]  # m (at most the paper hub's 0.10 m)
SLOPES = [0, 2.5, 5, 7.5, 10, 12.5, 15]  # deg (in steps of 5 deg to 30, none of these rovers climbed 15)
SPEED = 0.1  # m/s
DISTANCE = 2.0  # m


def course(out, soil):
    return common.derive_world(
        os.path.join(common.REPO, "worlds", "sand.world"), os.path.join(out, "slope_%s.world" % soil),
        name="slope_" + soil, edits={"soil": {"type": soil, "region": "-2 -3 %g 3" % (DISTANCE + 3)}},
        mission=[("drive_to", {"name": "top", "position": "%g 0" % DISTANCE, "tolerance": "0.1"})])


def main():
    ap = common.parser(__doc__)
    ap.add_argument("--soil", default="dry_sand")
    args = ap.parse_args()
    common.check_plotting()
    out = common.out_dir("soil_slope_" + args.soil)
    world = course(out, args.soil)
    rows = common.run_sweep(out, [
        "--world", world, "--quiet", "--duration", "%g" % (2.5 * DISTANCE / SPEED), "--set", "speed=%g" % SPEED,
        "--rover-preset", "paper", "--set", "gen.wheel.tread_radius=0.07",
        "--param", "gen.wheel.radius=" + ",".join("%g" % r for r in RADII),
        "--param", "gen.wheel.width=" + ",".join("%g" % w for w in WIDTHS),
        "--param", "slope_deg=" + ",".join("%g" % s for s in SLOPES)], jobs=args.jobs, allow_failures=True)
    table = {}
    for row in rows:
        key = (float(row["gen.wheel.radius"]), float(row["gen.wheel.width"]))
        table.setdefault(key, []).append((float(row["slope_deg"]), row["outcome"], common.num(row, "soil_mean_slip"),
                                          common.num(row, "soil_max_sinkage_m")))
    print("\n| wheel radius | wheel width | steepest slope climbed | mean slip there | deepest sinkage there | first failure |")
    print("|---|---|---|---|---|---|")
    best = {}
    for (r, w), runs in sorted(table.items()):
        runs.sort()
        failed = [(s, o) for s, o, _, _ in runs if o != "completed"]
        climbed = [run for run in runs if run[1] == "completed" and (not failed or run[0] < failed[0][0])]
        top = climbed[-1] if climbed else None
        best[(r, w)] = top
        print("| %.3f m | %.3f m | %s | %s | %s | %s |" % (
            r, w, "%g deg" % top[0] if top else "none", "%.2f" % top[2] if top else "-",
            "%.1f mm" % (1000 * top[3]) if top else "-", "%g deg %s" % failed[0] if failed else "none"))
    plot(table, best, args.soil)


def plot(table, best, soil):
    plt = common.pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    for w in WIDTHS:
        xs = [r for r in RADII if best.get((r, w))]
        axes[0].plot(xs, [best[(r, w)][0] for r in xs], "o-", label="width %g m" % w)
    axes[0].set_xlabel("wheel radius (m)")
    axes[0].set_ylabel("steepest slope climbed (deg)")
    axes[0].legend()
    for (r, w), runs in sorted(table.items()):
        done = [(s, slip) for s, o, slip, _ in runs if o == "completed"]
        if done:
            axes[1].plot([s for s, _ in done], [slip for _, slip in done], "o-", label="r %g, b %g" % (r, w))
    axes[1].set_xlabel("slope (deg)")
    axes[1].set_ylabel("mean wheel slip (completed runs)")
    axes[1].legend(fontsize=7, ncol=2)
    common.save(fig, "soil_slope.png", "The paper rover up slopes of %s at %g m/s" % (soil.replace("_", " "), SPEED))


if __name__ == "__main__":
    main()
