#!/usr/bin/env python3
"""Experiment 5, stability: the force-angle stability margin (Papadopoulos-Rey, stability.hpp) against
arm pose and slope, and the slope at which the rover tips over with the arm stowed and extended.

rover_sim has no slope key, and a <ramp> can only be driven onto up to the slope where the wheels slip.
A planar slope of angle s is the same physics as flat ground with gravity turned by s, so each run here is
worlds/flat.world with <physics gravity = 9.81 (sin s d - cos s z)>, d the downhill direction: -y
("lateral": the rover stands across the slope, its right side downhill) or -x ("longitudinal": facing
uphill). The mission moves the arm to the pose in 3 s and holds it 6 s; wheel friction is 3 (--set
friction=3) so that the rover tips before it slides. The margin is the telemetry's mean over the last 2 s
of the hold; a run that ends tipped_over has no margin.

Grid A: 4 poses x 2 directions x slopes 0..56 deg. Grid B: the extended arm turned by q1 = -150..150 deg
on 0 and 20 deg lateral slopes.

usage: scripts/experiments/stability.py [--jobs N]      (ROVER_SIM=path/to/rover_sim)
"""

import argparse
import collections
import json
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

POSES = {  # q1..q5 in degrees
    "stowed": (0, 140, -145, -80, 0),
    "forward": (0, 0, 0, 0, 0),
    "left (uphill)": (90, 0, 0, 0, 0),
    "right (downhill)": (-90, 0, 0, 0, 0),
}
SLOPES = list(range(0, 57, 2))
DIRECTIONS = {"lateral": (0.0, -1.0), "longitudinal": (-1.0, 0.0)}
YAWS = list(range(-150, 151, 30))
YAW_SLOPES = [0, 20]
HOLD, MOVE = 6.0, 3.0


def gravity(slope_deg, direction):
    s = math.radians(slope_deg)
    dx, dy = DIRECTIONS[direction]
    return "%.9f %.9f %.9f" % (9.81 * math.sin(s) * dx, 9.81 * math.sin(s) * dy, -9.81 * math.cos(s))


def world_for(out, tag, slope, direction, q):
    name = "stab_%s" % tag
    return common.derive_world(
        os.path.join(common.REPO, "worlds", "flat.world"), os.path.join(out, "worlds", name + ".world"), name=name,
        edits={"physics": {"gravity": gravity(slope, direction)}},
        mission=[("arm_joints", {"name": "pose", "q_deg": " ".join(str(v) for v in q), "duration": MOVE}),
                 ("wait", {"name": "hold", "duration": HOLD})])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=None)
    args = ap.parse_args()
    out = common.out_dir("stability")
    worlds = {}
    for direction in DIRECTIONS:
        for pose, q in POSES.items():
            for slope in SLOPES:
                tag = "A_%s_%s_%02d" % (direction, pose.split()[0], slope)
                worlds[world_for(out, tag, slope, direction, q)] = ("A", direction, pose, slope)
    for slope in YAW_SLOPES:
        for yaw in YAWS:
            tag = "B_lateral_yaw%+04d_%02d" % (yaw, slope)
            worlds[world_for(out, tag, slope, "lateral", (yaw, 0, 0, 0, 0))] = ("B", "lateral", yaw, slope)
    spec = os.path.join(out, "spec.json")
    with open(spec, "w") as f:
        json.dump({"duration": MOVE + HOLD + 1, "seeds": [1], "telemetry": True, "set": {"friction": 3},
                   "params": {"world": sorted(worlds)}}, f, indent=1)
    rows = common.run_sweep(out, ["--spec", spec, "--quiet"], jobs=args.jobs, allow_failures=True)
    analyse(out, rows, worlds)


def hold_margin(path):
    t = common.read_telemetry(path)
    end = t["time_s"][-1]
    vals = [m for ti, m in zip(t["time_s"], t["stability_margin_rad"]) if ti >= end - 2.0 and not math.isnan(m)]
    return math.degrees(statistics.fmean(vals)) if vals else math.nan


def analyse(out, rows, worlds):
    plt = common.pyplot()
    res = {}
    for r in rows:
        key = worlds[r["world"]]
        tipped = r["outcome"] == "tipped_over"
        margin = math.nan if tipped else hold_margin(os.path.join(out, "runs", r["run_id"], "telemetry.csv"))
        res[key] = {"tipped": tipped, "margin": margin, "outcome": r["outcome"], "slid": common.num(r, "distance_m"),
                    "min_run": math.degrees(common.num(r, "min_stability_margin"))}

    # Every run starts with the arm stretched forward (q = 0: rover_sim has no initial arm pose) and the
    # slope already there, so a pose is reached only if the rover survives the first 1-2 s in the forward
    # pose: a tip-over slope above the forward pose's cannot be observed. Hence also the estimate from the
    # margin held at moderate slopes: on the downhill edge the force angle falls one for one with the
    # slope, so tip slope ~ s + margin(s), the median over the stable slopes 16..30 deg (below the
    # slopes where the longitudinal runs creep downhill and unload their front wheels).
    print("\ndirection     pose               margin(0)  first tipped  s + margin(s)  max slide when stable")
    tip, predicted = {}, {}
    for direction in DIRECTIONS:
        for pose in POSES:
            seq = [(s, res[("A", direction, pose, s)]) for s in SLOPES]
            tipped = [s for s, v in seq if v["tipped"]]
            tip[(direction, pose)] = min(tipped) if tipped else None
            est = [s + v["margin"] for s, v in seq if 16 <= s <= 30 and not v["tipped"]]
            predicted[(direction, pose)] = statistics.median(est) if est else math.nan
            print("%-13s %-18s %6.1f deg %10s %11.1f deg %12.3f m" % (
                direction, pose, seq[0][1]["margin"], "%d deg" % min(tipped) if tipped else "> %d" % SLOPES[-1],
                predicted[(direction, pose)], max(v["slid"] for s, v in seq if not v["tipped"])))
    others = collections.Counter(v["outcome"] for v in res.values())
    print("outcomes:", dict(others))

    fig, ax = plt.subplots(1, 3, figsize=(16, 4.6))
    for a, direction in zip(ax[:2], DIRECTIONS):
        for pose in POSES:
            seq = [(s, res[("A", direction, pose, s)]) for s in SLOPES]
            line, = a.plot([s for s, v in seq if not v["tipped"]], [v["margin"] for s, v in seq if not v["tipped"]],
                           "o-", markersize=3, label="%s: est. tip %.0f deg" % (pose, predicted[(direction, pose)]))
            if tip[(direction, pose)] is not None:
                a.plot(tip[(direction, pose)], 0, "x", color=line.get_color(), markersize=10, markeredgewidth=2)
            a.plot(predicted[(direction, pose)], 0, "^", color=line.get_color(), markersize=7)
        a.axhline(0, color="k", linewidth=0.8)
        a.set_xlabel("slope (deg)")
        a.set_ylabel("stability margin while holding the pose (deg)")
        a.set_title("%s slope (%s)" % (direction, "right side downhill" if direction == "lateral" else "facing uphill"))
        a.plot([], [], "kx", markersize=9, markeredgewidth=2, label="first slope that tipped it")
        a.plot([], [], "k^", markersize=7, label="estimate s + margin(s)")
        a.legend(fontsize=7.5)
    a = ax[2]
    for slope in YAW_SLOPES:
        vals = [(y, res[("B", "lateral", y, slope)]) for y in YAWS]
        a.plot([y for y, v in vals if not v["tipped"]], [v["margin"] for y, v in vals if not v["tipped"]], "o-",
               label="lateral slope %d deg" % slope)
    a.set_xlabel("arm yaw q1, arm extended (deg; -90 = toward the right side, downhill)")
    a.set_ylabel("stability margin while holding the pose (deg)")
    a.set_title("Margin against arm yaw")
    a.legend(fontsize=8)
    common.save(fig, "stability_margin.png",
                title="Force-angle stability margin against slope and arm pose "
                      "(gravity tilted by the slope; friction 3)")


if __name__ == "__main__":
    main()
