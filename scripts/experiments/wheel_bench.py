#!/usr/bin/env python3
"""The single-wheel soil bench (docs/terramechanics.md): runs the wheel_bench example (the simulated
bench of worlds/wheel_bench.world on every shipped soil, measured through its joints, beside the library's
quasi-static Wong-Reece answer) and plots drawbar pull, driving torque and sinkage against slip into
docs/img/wheel_bench.png. The world's dry sand alone: rover_sim --world wheel_bench --telemetry FILE.

usage: wheel_bench.py [PATH_TO_wheel_bench]   (default: the newest build of this repository)"""

import csv
import glob
import io
import os
import subprocess
import sys

import common


def find_bench(argv):
    if len(argv) > 1:
        return argv[1]
    found = sorted(glob.glob(os.path.join(common.REPO, "build", "*", "examples", "wheel_bench")), key=os.path.getmtime)
    if not found:
        sys.exit("wheel_bench.py: no built examples/wheel_bench (build with -DMOBMANIP_BUILD_EXAMPLES=ON)")
    return found[-1]


def main(argv):
    common.check_plotting()
    rows = list(csv.DictReader(io.StringIO(subprocess.run([find_bench(argv)], check=True, capture_output=True,
                                                          text=True).stdout)))
    plt = common.pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    panels = [("drawbar_pull_n", "drawbar pull (N)"), ("torque_nm", "driving torque (N m)"),
              ("sinkage_m", "sinkage (mm)")]
    for soil in dict.fromkeys(r["soil"] for r in rows):
        mine = [r for r in rows if r["soil"] == soil]
        slip = [float(r["slip"]) for r in mine]
        for ax, (key, label) in zip(axes, panels):
            scale = 1000.0 if key == "sinkage_m" else 1.0
            line, = ax.plot(slip, [scale * float(r["model_" + key]) for r in mine], "-", label=soil + " (model)")
            ax.plot(slip, [scale * float(r[key]) for r in mine], "o", color=line.get_color(),
                    label=soil + " (simulated bench)")
            ax.set_xlabel("slip")
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
    axes[0].axhline(0.0, color="k", lw=0.6)
    axes[0].legend(fontsize=7)
    common.save(fig, "wheel_bench.png", "Wheel r = 0.1 m, b = 0.08 m, load 50 N: simulated bench (dots) vs Wong-Reece (lines)")


if __name__ == "__main__":
    main(sys.argv)
