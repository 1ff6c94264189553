#!/usr/bin/env python3
"""Experiment 1 for every preset: the highest single step each rover (paper, osr, msl) climbs, with the
protocol of climbing.py scaled to the rover.

Scaling: lengths of the course by the wheelbase k = (a + c) / 0.78 m (the paper rover's): the step 0.8 k
ahead, a goal 2.6 k ahead where all six wheels are on top, a top 4 k long and 2 k wide. Step heights in
wheel radii, h / r = 0.6 .. 5.4 in steps of 0.4 (climbing.py's 0.06 .. 0.54 m for r = 0.1 m), because
the rule of thumb and the suspension's geometry are in wheel sizes. Speeds as wheel rates, the same for
every rover: 0.4 and 2 rad/s (2 rad/s is stairs.world's 0.2 m/s on the paper rover). Stuck: less than
0.5 r of progress in 16 rad of wheel turn (climbing.py's 0.05 m in 8 s at 2 rad/s). Duration: 3 times
the goal distance at the cruise speed. The msl preset also climbs in Mars gravity (3.71 m/s^2). msl gets the stiffer contact it needs under 899 kg, and a second
msl rovers with more than the preset's (estimated) 300 N m wheel torque are generated through the sweep's
gen.KEY keys.

usage: scripts/experiments/climbing_presets.py [--jobs N]      (ROVER_SIM=path/to/rover_sim)
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

RATES = [0.4, 2.0]  # rad/s of the wheels: speed = rate * r
RATIOS = [round(0.6 + 0.4 * i, 1) for i in range(13)]  # step height / wheel radius
MORE_TORQUE = ["375", "450", "600"]  # N m, msl's wheel torque (the preset: 300)
STUCK_TURN = 16.0  # rad of wheel turn without 0.5 r of progress is stuck
MARS_G = 3.71  # m/s^2
# (label, preset, sweep arguments that choose the rover, gravity in m/s^2: None for the worlds' 9.81)
ROVERS = [
    ("paper", "paper", ["--set", "rover=paper"], None),
    ("osr", "osr", ["--set", "rover=osr"], None),
    ("msl", "msl", ["--set", "rover=msl"], None),
    # the preset's 300 N m wheel torque is an estimate: msl rovers generated with more
    ("msl, more torque", "msl", ["--rover-preset", "msl", "--param", "gen.wheel.torque=" + ",".join(MORE_TORQUE)],
     None),
    ("msl, Mars gravity", "msl", ["--set", "rover=msl"], MARS_G),
]
COLOURS = {"completed": "tab:green", "stuck": "tab:orange", "tipped_over": "tab:red", "timeout": "tab:gray",
           "diverged": "black", "": "magenta"}


def step_world(out, preset, gravity=None):
    """climbing.py's one-step world scaled to the preset's wheelbase, with `gravity` (m/s^2) if given."""
    p = common.preset(preset)
    k = common.wheelbase_scale(preset)
    r = p["wheel"]["radius"]
    name = "step_%s%s" % (preset, "" if gravity is None else "_g%g" % gravity)
    edits = {"stairs": {"position": "%g 0 0" % (0.8 * k), "steps": 1, "run": "%g" % k, "landing": "%g" % (3 * k),
                        "width": "%g" % (2 * k)},
             "outcome": {"stuck_distance": "%g" % (0.5 * r)}}
    if gravity is not None:
        edits["physics"] = {"gravity": "0 0 %g" % -gravity}
    return common.derive_world(
        os.path.join(common.REPO, "worlds", "stairs.world"), os.path.join(out, name + ".world"), name=name,
        edits=edits,
        mission=[("drive_to", {"name": "top", "position": "%g 0" % (2.6 * k), "tolerance": "%g" % (0.05 * k)})])


def main():
    args, out = common.start(__doc__, "climbing_presets")
    results = {}
    for label, preset, rover_args, gravity in ROVERS:
        r = common.preset(preset)["wheel"]["radius"]
        k = common.wheelbase_scale(preset)
        world = step_world(out, preset, gravity)
        for rate in RATES:
            speed = rate * r
            sub = os.path.join(out, common.slug(label), "rate_%g" % rate)
            course = ["--world", world, "--duration", "%g" % (3 * 2.6 * k / speed), "--quiet",
                      "--set", "speed=%g" % speed, "--set", "outcome.stuck_time=%g" % (STUCK_TURN / rate),
                      "--param", "step_height=" + ",".join("%g" % (h * r) for h in RATIOS)]
            rows = common.run_sweep(sub, course + rover_args + common.contact_args(preset), jobs=args.jobs,
                                    allow_failures=True)
            for row in rows:
                results.setdefault((series_name(label, preset, row, gravity), rate), []).append(
                    (float(row["step_height"]) / r, row["outcome"], float(row["sim_time_s"] or "nan")))
    for runs in results.values():
        runs.sort()
    report(results)
    plot(results)


def series_name(label, preset, row, gravity):
    """The rover of a row: its label; an msl rover named by its wheel torque (a generated one by its
    gen.wheel.torque) and the gravity when it is not the worlds'."""
    if preset != "msl":
        return label
    if row.get("gen.wheel.torque"):
        return "msl, %s N m" % row["gen.wheel.torque"]
    torque = "msl, %g N m (preset)" % common.preset(preset)["wheel"]["torque"]
    return torque if gravity is None else "%s, g = %g" % (torque, gravity)


def report(results):
    print("\n| rover | wheel rate | speed | every step up to | highest climbed | first failure | lowest tip-over |")
    print("|---|---|---|---|---|---|---|")
    order = labels(results)
    for (label, rate), runs in sorted(results.items(), key=lambda item: (order.index(item[0][0]), item[0][1])):
        r = common.preset(label.split(",")[0])["wheel"]["radius"]
        climbed = [h for h, o, _ in runs if o == "completed"]
        failed = [(h, o) for h, o, _ in runs if o != "completed"]
        reliable = max([h for h, _, _ in runs if h < failed[0][0]] if failed else climbed, default=0.0)
        tipped = [h for h, o, _ in runs if o == "tipped_over"]
        best = "%.1f r (%.3g m)" % (max(climbed), max(climbed) * r) if climbed else "none"
        print("| %s | %g rad/s | %.3g m/s | %.1f r (%.3g m, %.2f D) | %s | %s | %s |" % (
            label, rate, rate * r, reliable, reliable * r, reliable / 2, best,
            "%.1f r %s" % failed[0] if failed else "none",
            "%.1f r (%.3g m)" % (min(tipped), min(tipped) * r) if tipped else "none"))


def labels(results):
    """The rovers of `results` in the order they ran."""
    return list(dict.fromkeys(label for label, _ in results))


def plot(results):
    plt = common.pyplot()
    fig, axes = plt.subplots(1, len(RATES), figsize=(12, 4.2), sharey=True)
    names = labels(results)
    for ax, rate in zip(axes, RATES):
        for i, label in enumerate(names):
            for h, o, _ in results[(label, rate)]:
                ax.scatter(h, i, color=COLOURS.get(o, "magenta"), s=45, marker="s")
        ax.axvline(2.0, color="k", linestyle=":", linewidth=1)
        ax.text(2.05, len(names) - 0.6, "one wheel diameter", fontsize=8)
        ax.set_xlabel("step height / wheel radius (-)")
        ax.set_title("wheel rate %g rad/s (speed = %g r per second)" % (rate, rate))
        ax.set_yticks(range(len(names)))
        ax.set_yticklabels(names)
        ax.set_ylim(-0.6, len(names) - 0.3)
    seen = sorted({o for runs in results.values() for _, o, _ in runs})
    handles = [axes[-1].scatter([], [], color=COLOURS.get(o, "magenta"), marker="s") for o in seen]
    fig.legend(handles, [o or "failed run" for o in seen], loc="lower center", ncol=len(seen), fontsize=9,
               bbox_to_anchor=(0.5, -0.06))
    common.save(fig, "climbing_presets.png", title="One step, every preset: outcome against step height in wheel "
                "radii (course scaled to the wheelbase)")


if __name__ == "__main__":
    main()
