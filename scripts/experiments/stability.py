#!/usr/bin/env python3
"""Experiment 5, stability: the force-angle stability margin (Papadopoulos-Rey, stability.hpp) against
arm pose and slope, and the slope at which the rover tips over with the arm stowed and extended.

A <ramp> can only be driven onto up to the slope where the wheels slip, so the slope is rover_sim's
--set slope_deg=s (gravity tilted by s, the same physics as a planar slope) with --set slope_dir_deg, the
uphill direction: 90 ("lateral": the rover stands across the slope, its right side downhill) or 0
("longitudinal": facing uphill). The arm starts in the pose (--set arm.q) and the mission holds it 6 s;
wheel friction is 3 (--set friction=3) so that the rover tips before it slides. The margin is the
telemetry's mean over the last 2 s of the hold; a run that ends tipped_over has no margin (rover_sim
measures roll and pitch against the tilted gravity: tipped_over is |roll| or |pitch| > 60 deg on the slope).

Grid A: 4 poses x 2 directions x slopes 0..56 deg. Grid B: the extended arm turned by q1 = -145..145 deg
on 0 and 20 deg lateral slopes.

usage: scripts/experiments/stability.py [--jobs N]      (ROVER_SIM=path/to/rover_sim)
"""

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
DIRECTIONS = {"lateral": 90, "longitudinal": 0}  # slope_dir_deg: the uphill direction
YAWS = [-145] + list(range(-120, 121, 30)) + [145]  # deg; the joint limit is 2.6 rad = 149 deg
YAW_SLOPES = [0, 20]
HOLD = 6.0
NO_ARM = "no arm"


def arm_q(q_deg):
    """--set arm.q value (rad, comma-separated) of a pose in degrees."""
    return ",".join("%.6f" % math.radians(v) for v in q_deg)


def sweep(out, grid, slopes, directions, poses, jobs, sets=None, hold=HOLD):
    """One sweep.py grid (slope x direction x arm pose) into out/<grid>; rows keyed like analyse() wants.
    `poses` None: a rover without an arm, keyed as pose NO_ARM. `sets`: --set keys beyond friction 3
    (a rover, contact parameters); `hold`: seconds the mission holds the pose."""
    sub = os.path.join(out, grid)
    os.makedirs(sub, exist_ok=True)
    world = common.derive_world(
        os.path.join(common.REPO, "worlds", "flat.world"), os.path.join(sub, "stab.world"), name="stab_" + grid,
        mission=[("wait", {"name": "hold", "duration": hold})])
    spec = os.path.join(sub, "spec.json")
    params = {"slope_deg": slopes, "slope_dir_deg": [DIRECTIONS[d] for d in directions]}
    if poses is not None:
        params["arm.q"] = [arm_q(q) for q in poses.values()]
    with open(spec, "w") as f:
        json.dump({"world": world, "duration": hold + 1, "seeds": [1], "telemetry": True,
                   "set": dict({"friction": 3}, **(sets or {})), "params": params}, f, indent=1)
    rows = common.run_sweep(sub, ["--spec", spec, "--quiet"], jobs=jobs, allow_failures=True)
    by_dir = {str(v): k for k, v in DIRECTIONS.items()}
    by_q = {arm_q(q): name for name, q in (poses or {}).items()}
    keyed = []
    for r in rows:
        r["telemetry_path"] = os.path.join(sub, "runs", r["run_id"], "telemetry.csv")
        pose = by_q[r["arm.q"]] if poses is not None else NO_ARM
        keyed.append(((grid, by_dir[r["slope_dir_deg"]], pose, int(r["slope_deg"])), r))
    return keyed


def main():
    args, out = common.start(__doc__, "stability")
    keyed = sweep(out, "A", SLOPES, list(DIRECTIONS), POSES, args.jobs)
    keyed += sweep(out, "B", YAW_SLOPES, ["lateral"], {y: (y, 0, 0, 0, 0) for y in YAWS}, args.jobs)
    analyse(keyed)


def hold_margin(path):
    t = common.read_telemetry(path)
    end = t["time_s"][-1]
    vals = [m for ti, m in zip(t["time_s"], t["stability_margin_rad"]) if ti >= end - 2.0 and not math.isnan(m)]
    return math.degrees(statistics.fmean(vals)) if vals else math.nan


def analyse(keyed):
    plt = common.pyplot()
    res = {}
    for key, r in keyed:
        tipped = r["outcome"] == "tipped_over"
        margin = math.nan if tipped else hold_margin(r["telemetry_path"])
        res[key] = {"tipped": tipped, "margin": margin, "outcome": r["outcome"], "slid": common.num(r, "distance_m"),
                    "min_run": math.degrees(common.num(r, "min_stability_margin"))}

    # Every run starts in its pose on its slope (--set arm.q, --set slope_deg), so the first slope that
    # tips it is observed for every pose. The estimate from the margin held at moderate slopes is kept as
    # a cross-check: on the downhill edge the force angle falls one for one with the slope, so tip slope
    # ~ s + margin(s), the median over the stable slopes 16..30 deg (below the slopes where the
    # longitudinal runs creep downhill and unload their front wheels).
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
                      "(--set slope_deg: gravity tilted by the slope; arm starting in the pose; friction 3)")


if __name__ == "__main__":
    main()
