#!/usr/bin/env python3
"""Experiment 5 for every preset: the slope at which each rover (paper, osr, msl) tips over, with the
protocol of stability.py: --set slope_deg (gravity tilted by the slope), lateral (slope_dir_deg 90, right
side downhill) and longitudinal (0, facing uphill), slopes 0 .. 56 deg in 2 deg steps, wheel friction 3,
the arm starting in its pose and held. The arm poses are stability.py's forward, left (uphill) and
right (downhill) for the rovers with an arm (osr has none). The hold is 6 s times the square root of
the wheelbase scale (a tipping rover falls at a rate that goes with sqrt(g / length)); msl gets the
stiffer contact it needs under 899 kg and 50 solver iterations.

usage: scripts/experiments/stability_presets.py [--jobs N]      (ROVER_SIM=path/to/rover_sim)
"""

import collections
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
import stability  # noqa: E402

PRESETS = ["paper", "osr", "msl"]
POSES = {name: stability.POSES[name] for name in ("forward", "left (uphill)", "right (downhill)")}
EXTRA = {"msl": {"physics.iterations": 50}}
ROLL_AWAY_M = 1.0  # m: a standing rover that moved farther rolled away downhill
MARKERS = {"forward": "o-", "left (uphill)": "^-", "right (downhill)": "v-", stability.NO_ARM: "s-"}


def main():
    args, out = common.start(__doc__, "stability_presets")
    res = {}
    for preset in PRESETS:
        poses = POSES if common.preset(preset)["arm"] is not None else None
        sets = dict(common.PRESET_SETS.get(preset, {}), rover=preset, **EXTRA.get(preset, {}))
        hold = round(stability.HOLD * math.sqrt(common.wheelbase_scale(preset)), 1)
        for key, row in stability.sweep(out, preset, stability.SLOPES, list(stability.DIRECTIONS), poses, args.jobs,
                                        sets=sets, hold=hold):
            tipped = row["outcome"] == "tipped_over"
            res[key] = {"tipped": tipped, "outcome": row["outcome"], "slid": common.num(row, "distance_m"),
                        "margin": math.nan if tipped else stability.hold_margin(row["telemetry_path"])}
    report(res)
    plot(res)


def series(res, preset, direction, pose):
    return [(s, res[(preset, direction, pose, s)]) for s in stability.SLOPES]


def poses_of(preset):
    return list(POSES) if common.preset(preset)["arm"] is not None else [stability.NO_ARM]


def report(res):
    print("\n| rover | slope | pose | margin on flat ground | tipped over first at | s + margin(s), s = 16..30 "
          "| largest creep below %g m | rolls away (> %g m) from |" % (ROLL_AWAY_M, ROLL_AWAY_M))
    print("|---|---|---|---|---|---|---|")
    for preset in PRESETS:
        for direction in stability.DIRECTIONS:
            for pose in poses_of(preset):
                seq = series(res, preset, direction, pose)
                tipped = [s for s, v in seq if v["tipped"]]
                est = [s + v["margin"] for s, v in seq if 16 <= s <= 30 and not v["tipped"]]
                standing = [(s, v["slid"]) for s, v in seq if not v["tipped"]]
                away = [s for s, d in standing if d > ROLL_AWAY_M]
                print("| %s | %s | %s | %.1f deg | %s | %s | %.2f m | %s |" % (
                    preset, direction, pose, seq[0][1]["margin"],
                    "%d deg" % min(tipped) if tipped else "> %d deg" % stability.SLOPES[-1],
                    "%.1f deg" % statistics.median(est) if est else "-",
                    max(d for s, d in standing if d <= ROLL_AWAY_M), "%d deg" % min(away) if away else "-"))
    print("outcomes:", dict(collections.Counter(v["outcome"] for v in res.values())))


def plot(res):
    plt = common.pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.6), sharey=True)
    colours = {"paper": "tab:blue", "osr": "tab:green", "msl": "tab:red"}
    for ax, direction in zip(axes, stability.DIRECTIONS):
        for preset in PRESETS:
            for pose in poses_of(preset):
                seq = [(s, v) for s, v in series(res, preset, direction, pose) if not v["tipped"]]
                tipped = [s for s, v in series(res, preset, direction, pose) if v["tipped"]]
                ax.plot([s for s, _ in seq], [v["margin"] for _, v in seq], MARKERS[pose], markersize=3,
                        color=colours[preset], alpha=0.85, label="%s, %s" % (preset, pose))
                if tipped:
                    ax.plot(min(tipped), 0, "x", color=colours[preset], markersize=10, markeredgewidth=2)
        ax.axhline(0, color="k", linewidth=0.8)
        ax.set_xlabel("slope (deg)")
        side = "right side downhill" if direction == "lateral" else "facing uphill"
        ax.set_title("%s slope (%s)" % (direction, side))
    axes[0].set_ylabel("stability margin while holding the pose (deg)")
    axes[0].plot([], [], "kx", markersize=9, markeredgewidth=2, label="first slope that tipped it")
    axes[0].legend(fontsize=7, ncol=2)
    common.save(fig, "stability_presets.png", title="Force-angle stability margin against slope, every preset "
                "(friction 3; x: first slope that tipped it)")


if __name__ == "__main__":
    main()
