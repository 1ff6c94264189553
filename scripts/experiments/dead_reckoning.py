#!/usr/bin/env python3
"""Dead-reckoning drift from the simulated sensors (docs/validation.md section 6): runs the dead_reckoning
example with --csv and plots, for every world, the estimators' position and heading error against the
distance driven (docs/img/dead_reckoning_drift.png, at one cruise speed) and the final drift per metre at
every speed (docs/img/dead_reckoning_speeds.png).

usage: dead_reckoning.py [--speed V] [PATH_TO_dead_reckoning]
  default: the newest build of this repository; --speed picks the cruise speed of the first figure (0.2)"""

import argparse
import glob
import math
import os
import subprocess
import sys

import common

# the example's estimators (its kMethodNames), with the labels and colours of the plots
METHODS = [("wheels", "wheels only", "tab:red"), ("gyro", "wheels + gyro heading", "tab:blue"),
           ("filter", "PoseFilter", "tab:green"), ("gyro_biased", "wheels + gyro, biased gyro", "tab:purple"),
           ("filter_biased", "PoseFilter, biased gyro", "tab:olive")]
STYLES = {"gyro_biased": "--", "filter_biased": "--"}


def find_example(path):
    if path:
        return path
    found = sorted(glob.glob(os.path.join(common.REPO, "build", "examples", "dead_reckoning")) +
                   glob.glob(os.path.join(common.REPO, "build", "*", "examples", "dead_reckoning")),
                   key=os.path.getmtime)
    if not found:
        sys.exit("dead_reckoning.py: no built examples/dead_reckoning (build with -DMOBMANIP_BUILD_EXAMPLES=ON "
                 "-DMOBMANIP_BUILD_SIM=ON)")
    return found[-1]


def wrap(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


def errors(row, method):
    """(position error m, |heading error| deg) of one samples.csv row."""
    dx = common.num(row, method + "_x") - common.num(row, "x")
    dy = common.num(row, method + "_y") - common.num(row, "y")
    return math.hypot(dx, dy), abs(wrap(common.num(row, method + "_heading") - common.num(row, "yaw"))) * 180 / math.pi


def plot_drift(plt, samples, worlds, speed):
    fig, axes = plt.subplots(2, len(worlds), figsize=(4.3 * len(worlds), 7), squeeze=False)
    for col, world in enumerate(worlds):
        rows = [r for r in samples if r["world"] == world and math.isclose(float(r["speed"]), speed)]
        distance = [float(r["distance"]) for r in rows]
        for method, label, colour in METHODS:
            pos, head = zip(*(errors(r, method) for r in rows)) if rows else ((), ())
            style = STYLES.get(method, "-")
            axes[0][col].plot(distance, [max(p, 1e-4) for p in pos], style, color=colour, label=label)
            axes[1][col].plot(distance, [max(h, 1e-3) for h in head], style, color=colour, label=label)
        slipping = [d for d, r in zip(distance, rows) if r["slip_event"] == "1"]
        if slipping:
            axes[0][col].plot(slipping, [1.5e-4] * len(slipping), "|", color="k", ms=6, label="slip event (truth)")
        axes[0][col].set_title("%s, %.1f m/s" % (world, speed))
        axes[0][col].set_ylabel("position error (m)")
        axes[1][col].set_ylabel("heading error (deg)")
        axes[1][col].set_xlabel("distance driven (m)")
        for ax in axes[:, col] if hasattr(axes, "shape") else (axes[0][col], axes[1][col]):
            ax.set_yscale("log")
    axes[0][0].legend(fontsize=7, loc="upper left")
    common.save(fig, "dead_reckoning_drift.png", "Dead reckoning against ground truth (log scale)")


def plot_speeds(plt, runs, worlds):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    markers = ["o", "s", "^", "v", "D"]
    for w, world in enumerate(worlds):
        mine = sorted((r for r in runs if r["world"] == world), key=lambda r: float(r["speed"]))
        speeds = [float(r["speed"]) for r in mine]
        for method, label, colour in METHODS:
            pos = [100 * common.num(r, method + "_position") / common.num(r, "distance") for r in mine]
            head = [common.num(r, method + "_heading") * 180 / math.pi / common.num(r, "distance") for r in mine]
            kw = dict(color=colour, marker=markers[w % len(markers)], ls=STYLES.get(method, "-"))
            axes[0].plot(speeds, pos, label=label if w == 0 else None, **kw)
            axes[1].plot(speeds, head, **kw)
    for ax in axes:
        ax.set_yscale("log")
        ax.set_xlabel("cruise speed (m/s)")
    axes[0].set_ylabel("final position error (% of distance)")
    axes[1].set_ylabel("final heading error (deg/m)")
    for w, world in enumerate(worlds):
        axes[1].plot([], [], "k", marker=markers[w % len(markers)], ls="none", label=world)
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7)
    common.save(fig, "dead_reckoning_speeds.png", "Final drift of each run")


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("example", nargs="?", help="the dead_reckoning executable")
    parser.add_argument("--speed", type=float, default=0.2, help="cruise speed of the drift figure (m/s)")
    args = parser.parse_args(argv[1:])
    common.check_plotting()
    out = common.out_dir("dead_reckoning")
    cmd = [find_example(args.example), "--csv", out]
    print("+ " + " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)
    samples = common.read_csv(os.path.join(out, "samples.csv"))
    runs = common.read_csv(os.path.join(out, "runs.csv"))
    worlds = list(dict.fromkeys(r["world"] for r in runs))
    plt = common.pyplot()
    plot_drift(plt, samples, worlds, args.speed)
    plot_speeds(plt, runs, worlds)


if __name__ == "__main__":
    main(sys.argv)
