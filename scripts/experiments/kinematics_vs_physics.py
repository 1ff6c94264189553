#!/usr/bin/env python3
"""Experiment 4, the kinematic model against physics: how well the 6-wheel model (eq. 10, corrected: the
least-squares twist_from_wheels of rocker_bogie.hpp) predicts the body twist from the wheel rates and
steering angles, and how much the wheels slip, against terrain roughness and speed.

World: worlds/terrain.world (a value-noise heightfield; three waypoints, so the rover also turns), 40 s.
Grid: terrain.amplitude (peak-to-peak height, m) x speed (m/s) x 2 seeds (each a different terrain).
From each run's telemetry (50 Hz):
  measured twist  = body-frame velocity (R^T dp/dt, central differences) x and y, and the yaw rate;
  predicted twist = xi = (sum M_i^T M_i)^-1 sum M_i^T r phi_dot_i (cos g_i, sin g_i), M_i = [1 0 -y_i; 0 1 x_i],
                    the model's wheel positions (a = 0.40, c = 0.38, b = 0.70 m; r = 0.10 m);
  twist error     = rms over time of |v_pred - v_meas| (m/s) and |w_pred - w_meas| (rad/s);
  slip            = 1 - v_meas / v_pred along the body x axis while driving (v_pred > 0.05 m/s): its time
                    mean (signed: systematic loss) and mean absolute value (how much it varies).

usage: scripts/experiments/kinematics_vs_physics.py [--jobs N]      (ROVER_SIM=path/to/rover_sim)
"""

import collections
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

AMPLITUDES = [0.0, 0.1, 0.2, 0.3, 0.4, 0.6]
SPEEDS = [0.1, 0.2, 0.3, 0.5, 0.8]
A, C, B, R = 0.40, 0.38, 0.70, 0.10
# Table 2 order: 1 front-left, 2 middle-left, 3 rear-left, 4 rear-right, 5 middle-right, 6 front-right
WHEELS = [(A, B / 2), (0.0, B / 2), (-C, B / 2), (-C, -B / 2), (0.0, -B / 2), (A, -B / 2)]
STEER_COLUMN = {0: "steer_1_rad", 2: "steer_3_rad", 3: "steer_4_rad", 5: "steer_6_rad"}


def normal_inverse():
    n = [[0.0] * 3 for _ in range(3)]
    for x, y in WHEELS:
        n[0][0] += 1.0
        n[1][1] += 1.0
        n[0][2] -= y
        n[1][2] += x
        n[2][2] += x * x + y * y
    n[2][0], n[2][1] = n[0][2], n[1][2]
    return invert3(n)


def invert3(m):
    (a, b, c), (d, e, f), (g, h, i) = m
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    adj = [[e * i - f * h, c * h - b * i, b * f - c * e],
           [f * g - d * i, a * i - c * g, c * d - a * f],
           [d * h - e * g, b * g - a * h, a * e - b * d]]
    return [[v / det for v in row] for row in adj]


NINV = normal_inverse()


def predicted_twist(rates, steers):
    """The model's body twist (vx, vy, w) from six wheel rates (rad/s) and steering angles (rad)."""
    rhs = [0.0, 0.0, 0.0]
    for (x, y), phid, g in zip(WHEELS, rates, steers):
        ux, uy = R * phid * math.cos(g), R * phid * math.sin(g)
        # M_i^T (ux, uy) with M_i = [1 0 -y; 0 1 x]
        rhs[0] += ux
        rhs[1] += uy
        rhs[2] += -y * ux + x * uy
    return [sum(NINV[r][k] * rhs[k] for k in range(3)) for r in range(3)]


def rotation(roll, pitch, yaw):
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def run_metrics(t):
    n = len(t["time_s"])
    ev, ew, slips = [], [], []
    for i in range(1, n - 1):
        dt = t["time_s"][i + 1] - t["time_s"][i - 1]
        vw = [(t[c][i + 1] - t[c][i - 1]) / dt for c in ("x_m", "y_m", "z_m")]
        Rm = rotation(t["roll_rad"][i], t["pitch_rad"][i], t["yaw_rad"][i])
        vb = [sum(Rm[r][k] * vw[r] for r in range(3)) for k in range(3)]
        dyaw = math.remainder(t["yaw_rad"][i + 1] - t["yaw_rad"][i - 1], 2 * math.pi)
        w = dyaw / dt
        rates = [t["wheel_rate_%d_rad_s" % (k + 1)][i] for k in range(6)]
        steers = [t[STEER_COLUMN[k]][i] if k in STEER_COLUMN else 0.0 for k in range(6)]
        vx, vy, wp = predicted_twist(rates, steers)
        if abs(vx) < 0.05 and abs(wp) < 0.05:
            continue  # standing (start, arrival): nothing to predict
        ev.append(math.hypot(vx - vb[0], vy - vb[1]))
        ew.append(abs(wp - w))
        if vx > 0.05:
            slips.append(1.0 - vb[0] / vx)
    if not ev:
        return None
    return {"v_err": math.sqrt(statistics.fmean(e * e for e in ev)),
            "w_err": math.sqrt(statistics.fmean(e * e for e in ew)),
            "slip": statistics.fmean(slips) if slips else math.nan,
            "slip_abs": statistics.fmean(abs(v) for v in slips) if slips else math.nan,
            "slip_p95": sorted(slips)[int(0.95 * (len(slips) - 1))] if slips else math.nan}


def main():
    args, out = common.start(__doc__, "kinematics_vs_physics")
    rows = common.run_sweep(out, ["--world", "terrain.world", "--duration", "40", "--seeds", "1:2", "--telemetry",
                                  "--quiet", "--param", "terrain.amplitude=" + ",".join(map(str, AMPLITUDES)),
                                  "--param", "speed=" + ",".join(map(str, SPEEDS))],
                           jobs=args.jobs, allow_failures=True)
    analyse(out, rows)


def analyse(out, rows):
    plt = common.pyplot()
    agg = collections.defaultdict(list)
    outcomes = collections.Counter()
    for r in rows:
        if r["status"] != "ok":
            continue
        m = run_metrics(common.read_telemetry(os.path.join(out, "runs", r["run_id"], "telemetry.csv")))
        outcomes[(float(r["terrain.amplitude"]), r["outcome"])] += 1
        if m:
            agg[(float(r["terrain.amplitude"]), float(r["speed"]))].append(m)
    mean = {k: {q: statistics.fmean(m[q] for m in ms) for q in ms[0]} for k, ms in agg.items()}
    print("\namplitude speed  v error (m/s)  rel. to speed  yaw-rate error (rad/s)  mean slip  mean |slip|"
          "  95th pct slip")
    for (amp, v), m in sorted(mean.items()):
        print("%9.2f %5.2f  %13.4f  %12.1f %%  %22.4f  %8.1f %%  %9.1f %%  %10.1f %%" % (
            amp, v, m["v_err"], 100 * m["v_err"] / v, m["w_err"], 100 * m["slip"], 100 * m["slip_abs"],
            100 * m["slip_p95"]))
    print("outcomes:", dict(sorted(outcomes.items())))

    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    for v in SPEEDS:
        amps = [a for a in AMPLITUDES if (a, v) in mean]
        ax[0].plot(amps, [100 * mean[(a, v)]["v_err"] / v for a in amps], "o-", label="%.1f m/s" % v)
        ax[1].plot(amps, [mean[(a, v)]["w_err"] for a in amps], "o-", label="%.1f m/s" % v)
        line, = ax[2].plot(amps, [100 * mean[(a, v)]["slip_abs"] for a in amps], "o-", label="%.1f m/s" % v)
        ax[2].plot(amps, [100 * mean[(a, v)]["slip"] for a in amps], ":", color=line.get_color())
    ax[0].set_ylabel("rms |v_model - v_physics| / speed (%)")
    ax[0].set_title("Linear velocity prediction error")
    ax[1].set_ylabel("rms |w_model - w_physics| (rad/s)")
    ax[1].set_title("Yaw rate prediction error")
    ax[2].set_ylabel("longitudinal slip 1 - v/v_model (%)")
    ax[2].set_title("Slip: mean |s| (solid), mean s (dotted)")
    for a in ax:
        a.set_xlabel("terrain amplitude, peak to peak (m)")
        a.legend(title="cruise speed", fontsize=8)
    common.save(fig, "kinematics_vs_physics.png",
                title="Kinematic model (eq. 10, least squares) vs ODE on terrain.world; "
                      "mean of 2 terrains, 40 s each")


if __name__ == "__main__":
    main()
