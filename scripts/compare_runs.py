#!/usr/bin/env python3
"""Behaviour-unchanged check: runs every world of worlds/ (teleop.world excepted: it needs an input device)
with two rover_sim builds and compares what they wrote.

A refactoring must give bit-identical telemetry; a change that alters the physics must still agree on
each world's outcome and end within --pose-tol of the same final pose (then say why in the commit).

usage: scripts/compare_runs.py BASE_ROVER_SIM NEW_ROVER_SIM [--worlds a,b] [--pose-tol M] [--out DIR]
exit status: 0 every world agrees, 1 a world differs, 2 bad usage or a run that failed to start.
"""
import argparse
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent


def run(exe, world, out):
    out.mkdir(parents=True, exist_ok=True)
    summary, telemetry = out / "summary.json", out / "telemetry.csv"
    cmd = [exe, "--world", str(world), "--quiet", "--summary", str(summary), "--telemetry", str(telemetry)]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if proc.returncode not in (0, 1) or not summary.exists():
        sys.exit(f"compare_runs: {exe} --world {world.name} exited {proc.returncode}: {proc.stderr.strip()}")
    return json.loads(summary.read_text()), telemetry.read_bytes()


def pose_distance(a, b):
    return math.dist([a["x"], a["y"], a["z"]], [b["x"], b["y"], b["z"]])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("base")
    ap.add_argument("new")
    ap.add_argument("--worlds", help="comma-separated world names (default: every world but teleop)")
    ap.add_argument("--pose-tol", type=float, default=1e-3, help="final position tolerance, m (default 1 mm)")
    ap.add_argument("--out", help="keep the runs' outputs in this folder")
    args = ap.parse_args()
    for exe in (args.base, args.new):
        if not os.access(exe, os.X_OK):
            ap.error(f"not an executable: {exe}")
    if args.worlds:
        worlds = [ROOT / "worlds" / f"{w.removesuffix('.world')}.world" for w in args.worlds.split(",")]
    else:
        worlds = sorted(w for w in (ROOT / "worlds").glob("*.world") if w.stem != "teleop")
    out = pathlib.Path(args.out) if args.out else pathlib.Path(tempfile.mkdtemp(prefix="compare_runs."))
    differ = 0
    print(f"{'world':<10} {'outcome':<22} {'telemetry':<10} {'final dx m':>11} {'RTF base':>9} {'RTF new':>8}")
    for w in worlds:
        if not w.exists():
            ap.error(f"no such world: {w}")
        sa, ta = run(args.base, w, out / "base" / w.stem)
        sb, tb = run(args.new, w, out / "new" / w.stem)
        same_outcome = sa["outcome"] == sb["outcome"]
        dx = pose_distance(sa["final_pose"], sb["final_pose"])
        identical = ta == tb
        ok = same_outcome and dx <= args.pose_tol
        differ += not ok
        outcome = sa["outcome"] if same_outcome else f"{sa['outcome']}->{sb['outcome']}"
        print(f"{w.stem:<10} {outcome:<22} {'identical' if identical else 'differs':<10} {dx:>11.3g} "
              f"{sa['real_time_factor']:>9.1f} {sb['real_time_factor']:>8.1f}{'' if ok else '  <-- differs'}")
    print(f"outputs in {out}")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
