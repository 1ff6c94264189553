#!/usr/bin/env python3
"""Experiment 2, suspension on rocks (the paper's Fig. 11): body roll and pitch, rocker and bogie angles
and the contact points while crossing worlds/rocks.world, with the rocker-bogie free and
with it locked, on the world's rocks (up to 0.22 m, about one wheel diameter) and on a rougher field
(--set rocks.size_max=0.32).

The locked rover is the same world with --set suspension.locked=1: the rockers and bogies are merged
into the chassis at their spawn angle (0), perfectly rigid, and the differential is not built (the
printed rocker/bogie ranges are 0). Seeds change the rock field.

usage: scripts/experiments/suspension.py [--jobs N]      (ROVER_SIM=path/to/rover_sim)
"""

import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

SEEDS = "1:4"
SIZES = ["0.22", "0.32"]  # m, largest rock diameter: the world's, and a rougher field


def main():
    args, out = common.start(__doc__, "suspension")
    world = os.path.join(common.REPO, "worlds", "rocks.world")
    rows = common.run_sweep(out, ["--world", world, "--param", "suspension.locked=0,1", "--param",
                                  "rocks.size_max=" + ",".join(SIZES), "--seeds", SEEDS, "--telemetry", "--quiet"],
                            jobs=args.jobs, allow_failures=True)
    analyse(out, rows)


def metrics(t):
    """Per-run statistics from telemetry columns while the rover is on the rock field (1.2 <= x <= 8.5)."""
    idx = [i for i, x in enumerate(t["x_m"]) if 0.8 <= x <= 8.9]
    deg = 180.0 / math.pi
    pick = lambda col: [t[col][i] for i in idx]
    dt = t["time_s"][1] - t["time_s"][0]
    pitch, roll = pick("pitch_rad"), pick("roll_rad")
    rate = [abs(b - a) / dt * deg for series in (pitch, roll) for a, b in zip(series, series[1:])]
    contacts = pick("contacts")
    return {
        "max_roll": max(abs(v) for v in roll) * deg,
        "max_pitch": max(abs(v) for v in pitch) * deg,
        "rms_rate": math.sqrt(statistics.fmean(r * r for r in rate)),
        "all6": sum(1 for c in contacts if c >= 6) / len(contacts),
        "min_contacts": min(contacts),
        "rocker_range": (max(pick("rocker_left_rad")) - min(pick("rocker_left_rad"))) * deg,
        "bogie_range": (max(pick("bogie_left_rad") + pick("bogie_right_rad")) -
                        min(pick("bogie_left_rad") + pick("bogie_right_rad"))) * deg,
        "crossing_s": t["time_s"][idx[-1]] - t["time_s"][idx[0]] if idx else math.nan,
    }


def analyse(out, rows):
    plt = common.pyplot()
    label = lambda r: "locked" if r["suspension.locked"] == "1" else "free"
    stats = {(k, size): [] for k in ("free", "locked") for size in SIZES}
    print("\nsuspension rocks<= seed outcome   max|roll| max|pitch| rms rate  >=6 contacts  min contacts"
          "  rocker/bogie range (deg)")
    tele = {}
    for r in rows:
        t = common.read_telemetry(os.path.join(out, "runs", r["run_id"], "telemetry.csv"))
        m = metrics(t)
        m["outcome"] = r["outcome"]
        stats[(label(r), r["rocks.size_max"])].append(m)
        tele[(label(r), r["rocks.size_max"], int(r["seed"]))] = t
        print("%-10s %6s m %4s %-10s %6.1f %9.1f %9.1f %10.0f %% %10d %10.1f / %.1f" % (
            label(r), r["rocks.size_max"], r["seed"], r["outcome"], m["max_roll"], m["max_pitch"], m["rms_rate"], 100 * m["all6"],
            m["min_contacts"], m["rocker_range"], m["bogie_range"]))
    for k, ms in stats.items():
        print("%-7s rocks <= %s m, mean over seeds: max|roll| %.1f deg, max|pitch| %.1f deg, rms angular rate %.1f deg/s, "
              ">= 6 contact points %.0f %% of the time, completed %d/%d" % (
                  k[0], k[1], statistics.fmean(m["max_roll"] for m in ms), statistics.fmean(m["max_pitch"] for m in ms),
                  statistics.fmean(m["rms_rate"] for m in ms), 100 * statistics.fmean(m["all6"] for m in ms),
                  sum(m["outcome"] == "completed" for m in ms), len(ms)))

    seed = min(s for _, _, s in tele)
    deg = 180.0 / math.pi
    fig, ax = plt.subplots(4, 1, figsize=(10, 10), sharex=True)
    for name, style in (("free", "-"), ("locked", "--")):
        t = tele[(name, SIZES[0], seed)]
        x = t["x_m"]
        ax[0].plot(x, [v * deg for v in t["roll_rad"]], style, label="roll, %s" % name)
        ax[0].plot(x, [v * deg for v in t["pitch_rad"]], style, label="pitch, %s" % name)
        if name == "free":
            ax[1].plot(x, [v * deg for v in t["rocker_left_rad"]], label="rocker left")
            ax[1].plot(x, [v * deg for v in t["rocker_right_rad"]], label="rocker right")
            ax[1].plot(x, [v * deg for v in t["bogie_left_rad"]], label="bogie left")
            ax[1].plot(x, [v * deg for v in t["bogie_right_rad"]], label="bogie right")
        else:
            ax[2].plot(x, [v * deg for v in t["rocker_left_rad"]], label="rocker left")
            ax[2].plot(x, [v * deg for v in t["bogie_left_rad"]], label="bogie left")
            ax[2].plot(x, [v * deg for v in t["bogie_right_rad"]], label="bogie right")
        ax[3].plot(x, t["contacts"], style, label=name, alpha=0.8)
    ax[0].set_ylabel("body angle (deg)")
    ax[0].set_title("rocks.world (seed %d): body roll and pitch, suspension free (solid) and locked (dashed)"
                    % seed)
    ax[1].set_ylabel("joint angle (deg)")
    ax[1].set_title("Rocker and bogie angles, suspension free")
    ax[2].set_ylabel("joint angle (deg)")
    ax[2].set_title("Rocker and bogie angles, suspension locked (--set suspension.locked=1: rigid)")
    ax[3].set_ylabel("contact points (-)")
    ax[3].set_title("Contact points with the world (one per wheel on flat ground; "
                    "a wheel on a rock and the ground counts 2)", fontsize=9)
    ax[3].set_xlabel("body x (m); rocks lie between x = 1.2 and 8.5 m")
    ax[3].set_ylim(-0.2, 8.5)
    for a in ax:
        a.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    common.save(fig, "suspension_rocks.png")

    fig, ax = plt.subplots(1, 4, figsize=(13, 3.6))
    keys = [("max_roll", "max |roll| (deg)"), ("max_pitch", "max |pitch| (deg)"),
            ("rms_rate", "rms body angular rate (deg/s)"), ("all6", "time with >= 6 contact points (%)")]
    for a, (k, title) in zip(ax, keys):
        for j, size in enumerate(SIZES):
            for i, name in enumerate(("free", "locked")):
                x = 3 * j + i
                vals = [m[k] * (100 if k == "all6" else 1) for m in stats[(name, size)]]
                a.bar(x, statistics.fmean(vals), color=("tab:blue", "tab:red")[i], alpha=0.6,
                      label=name if j == 0 else None)
                a.plot([x] * len(vals), vals, "k.", markersize=6)
        a.set_xticks([3 * j + 0.5 for j in range(len(SIZES))])
        a.set_xticklabels(SIZES)
        a.set_xlabel("largest rock diameter (m)")
        a.set_title(title, fontsize=9)
    ax[0].set_ylabel("value (bars: mean; dots: seeds)")
    ax[-1].legend(title="suspension", fontsize=8)
    common.save(fig, "suspension_summary.png",
                title="Suspension free vs locked, %d rock fields (seeds) each, rocks up to 0.22 m (the world's) "
                      "and 0.32 m" % len(stats[("free", SIZES[0])]))


if __name__ == "__main__":
    main()
