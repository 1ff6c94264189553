#!/usr/bin/env python3
"""Experiment 3, the arm's straight line (the paper's Fig. 12): tool path, joint trajectories and the
tool's distance from the line, in kinematics and in physics.

Kinematics: examples/line_experiment (the library's plan_cartesian_line) from q = (-0.5, 0.6, -1.2, 0.3,
0) rad, 0.3 m along +y of the arm frame at up to 0.05 m/s. Physics: rover_sim on flat ground, the rover
standing still; the mission moves the arm to the same q (arm_joints), then runs the same line (arm_line
in the arm frame, 0.05 m/s peak); the telemetry's tool position (measured) and tool_cmd (commanded) are
compared with the segment. Seeds 1..3 (flat ground: they should agree).

usage: scripts/experiments/arm_line.py [--line-experiment PATH]   (ROVER_SIM=path/to/rover_sim)
"""

import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

Q_START = [-0.5, 0.6, -1.2, 0.3, 0.0]  # rad
DELTA = [0.0, 0.3, 0.0]                # m, arm frame
SPEED = 0.05                           # m/s
ARM_BASE = (0.20, 0.0, 0.13)           # m, arm frame origin in base_link (docs/robot.md)


def find_line_experiment(explicit):
    sim = common.rover_sim()
    build = os.path.dirname(os.path.dirname(os.path.dirname(sim)))
    for c in [explicit, os.environ.get("LINE_EXPERIMENT"), os.path.join(build, "examples", "line_experiment")]:
        if c and os.access(c, os.X_OK):
            return c
    sys.exit("build the line_experiment example (cmake --build BUILD --target line_experiment) or pass its path")


def main():
    ap = common.parser(__doc__)
    ap.add_argument("--line-experiment")
    args = ap.parse_args()
    common.check_plotting()
    out = common.out_dir("arm_line")

    kin_csv = os.path.join(out, "kinematics.csv")
    cmd = [find_line_experiment(args.line_experiment), "--csv", kin_csv, "--q"] + [str(v) for v in Q_START] + \
          ["--delta"] + [str(v) for v in DELTA] + ["--speed", str(SPEED)]
    print("+ " + " ".join(cmd))
    text = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    print(text)
    info = {line.split()[0]: line.split()[1:] for line in text.splitlines()}
    start = [float(v) for v in info["start"]]
    goal = [float(v) for v in info["goal"]]

    world = common.derive_world(
        os.path.join(common.REPO, "worlds", "flat.world"), os.path.join(out, "arm_line.world"), name="arm_line",
        mission=[("arm_joints", {"name": "to_start", "q_deg": " ".join("%.6f" % math.degrees(q) for q in Q_START),
                                 "duration": 3}),
                 ("wait", {"name": "settle", "duration": 1}),
                 ("arm_line", {"name": "line", "to": "%.6f %.6f %.6f" % tuple(goal), "frame": "arm",
                               "speed": SPEED}),
                 ("wait", {"name": "hold", "duration": 1})])
    rows = common.run_sweep(out, ["--world", world, "--duration", "30", "--seeds", "1:3", "--telemetry",
                                  "--set", "telemetry.rate=100", "--quiet"], jobs=args.jobs)
    analyse(out, rows, kin_csv, start, goal)


def world_to_arm(t, i, p):
    """A world point into the arm frame through the measured body pose of telemetry row i."""
    cr, sr = math.cos(t["roll_rad"][i]), math.sin(t["roll_rad"][i])
    cp, sp = math.cos(t["pitch_rad"][i]), math.sin(t["pitch_rad"][i])
    cy, sy = math.cos(t["yaw_rad"][i]), math.sin(t["yaw_rad"][i])
    R = [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
         [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
         [-sp, cp * sr, cp * cr]]
    d = [p[k] - (t["x_m"][i], t["y_m"][i], t["z_m"][i])[k] for k in range(3)]
    body = [sum(R[r][k] * d[r] for r in range(3)) for k in range(3)]  # R^T d
    return [body[k] - ARM_BASE[k] for k in range(3)]


def along_and_off(p, a, b):
    """(fraction along the segment a-b, distance from the segment) of point p."""
    ab = [b[k] - a[k] for k in range(3)]
    L2 = sum(v * v for v in ab)
    s = max(0.0, min(1.0, sum((p[k] - a[k]) * ab[k] for k in range(3)) / L2))
    return s, math.dist(p, [a[k] + s * ab[k] for k in range(3)])


def analyse(out, rows, kin_csv, start, goal):
    plt = common.pyplot()
    kin = common.read_telemetry(kin_csv)
    k_s, k_dev = [], []
    for i in range(len(kin["time_s"])):
        s, d = along_and_off([kin["tool_x_m"][i], kin["tool_y_m"][i], kin["tool_z_m"][i]], start, goal)
        k_s.append(s)
        k_dev.append(d)
    k_lag = [math.dist([kin["cmd_x_m"][i], kin["cmd_y_m"][i], kin["cmd_z_m"][i]],
                       [kin["tool_x_m"][i], kin["tool_y_m"][i], kin["tool_z_m"][i]]) for i in range(len(k_s))]
    print("kinematics: %.2f s, max distance from the line %.2e m, max |actual - commanded| %.2e m"
          % (kin["time_s"][-1], max(k_dev), max(k_lag)))

    phys = []
    for r in rows:
        t = common.read_telemetry(os.path.join(out, "runs", r["run_id"], "telemetry.csv"))
        # the line phase: tool_cmd moves away from the start (the arm_joints phase has no tool command)
        idx = [i for i in range(len(t["time_s"])) if not math.isnan(t["tool_cmd_x_m"][i])]
        act = [world_to_arm(t, i, (t["tool_x_m"][i], t["tool_y_m"][i], t["tool_z_m"][i])) for i in idx]
        cmd = [world_to_arm(t, i, (t["tool_cmd_x_m"][i], t["tool_cmd_y_m"][i], t["tool_cmd_z_m"][i])) for i in idx]
        # the physics line starts where the arm_joints move left the tool (servo error under gravity), so
        # its deviation is measured from its own commanded segment
        a_cmd, b_cmd = cmd[0], cmd[-1]
        s_dev = [along_and_off(p, a_cmd, b_cmd) for p in act]
        moving = [j for j in range(len(idx)) if 0.0 < s_dev[j][0] < 1.0 or j == 0]
        track = [math.dist(a, c) for a, c in zip(act, cmd)]
        q = {k: [t["arm_q%d_rad" % k][i] for i in idx] for k in range(1, 6)}
        end_err = math.dist(act[-1], goal)
        phys.append({"a": a_cmd, "b": b_cmd, "start_offset": math.dist(a_cmd, start), "seed": r["seed"],
                     "t": [t["time_s"][i] - t["time_s"][idx[0]] for i in idx], "act": act,
                     "s": [v[0] for v in s_dev], "dev": [v[1] for v in s_dev], "track": track, "q": q,
                     "end_err": end_err, "outcome": r["outcome"], "goal_err": r.get("goal_line_error_m", "")})
        print("physics seed %s: %s, line %.2f s, max distance from the line %.2e m, max |measured - commanded| "
              "%.2e m, end error %.2e m, line start %.2e m from the kinematic start, summary goal error %s m" % (
                  r["seed"], r["outcome"], phys[-1]["t"][-1], max(phys[-1]["dev"][j] for j in moving), max(track),
                  end_err, phys[-1]["start_offset"], r.get("goal_line_error_m", "?")))

    p0 = phys[0]
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    a = ax[0][0]
    a.plot(kin["tool_y_m"], [1000 * (v - start[0]) for v in kin["tool_x_m"]], "-", label="kinematics, x")
    a.plot(kin["tool_y_m"], [1000 * (v - start[2]) for v in kin["tool_z_m"]], "-", label="kinematics, z")
    a.plot([p[1] for p in p0["act"]], [1000 * (p[0] - p0["a"][0]) for p in p0["act"]], "--", linewidth=0.8,
           label="physics seed %s, x" % p0["seed"])
    a.plot([p[1] for p in p0["act"]], [1000 * (p[2] - p0["a"][2]) for p in p0["act"]], "--", linewidth=0.8,
           label="physics seed %s, z" % p0["seed"])
    a.set_xlabel("tool y, arm frame (m): the line runs from y = %.2f to %.2f m" % (start[1], goal[1]))
    a.set_ylabel("tool x and z minus the line's (mm)")
    a.set_title("Tool path: offset across the line")
    a.legend(fontsize=8)
    a = ax[0][1]
    a.semilogy(k_s, [max(d, 1e-9) for d in k_dev], label="kinematics")
    for p in phys:
        a.semilogy(p["s"], [max(d, 1e-9) for d in p["dev"]], "--", label="physics, seed %s" % p["seed"])
    a.set_xlabel("progress along the line (-)")
    a.set_ylabel("distance of the tool from the line (m)")
    a.set_title("Deviation from the straight line")
    a.legend(fontsize=8)
    a = ax[1][0]
    for k in range(1, 6):
        line, = a.plot(kin["time_s"], kin["q%d_rad" % k], "-", label="q%d" % k)
        a.plot(p0["t"], p0["q"][k], "--", color=line.get_color())
    a.set_xlabel("time from the start of the line (s)")
    a.set_ylabel("joint angle (rad)")
    a.set_title("Joint trajectories: kinematics (solid), physics (dashed)")
    a.legend(fontsize=8, ncol=5)
    a = ax[1][1]
    a.plot(kin["time_s"], [1000 * v for v in k_lag], label="kinematics: |FK(q) - commanded|")
    for p in phys:
        a.plot(p["t"], [1000 * v for v in p["track"]], "--",
               label="physics seed %s: |measured - commanded|" % p["seed"])
    a.set_xlabel("time from the start of the line (s)")
    a.set_ylabel("tracking error (mm)")
    a.set_title("Tool tracking error along the motion")
    a.legend(fontsize=8)
    common.save(fig, "arm_line.png",
                title="Straight line of 0.3 m along +y of the arm frame at 0.05 m/s (Fig. 12)")


if __name__ == "__main__":
    main()
