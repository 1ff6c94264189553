#!/usr/bin/env python3
"""Tests of scripts/sweep.py against a real rover_sim (and a fake one for failures rover_sim never makes).

usage: python3 test/sweep_test.py PATH/TO/rover_sim   (ctest: sweep_tool)
"""

import csv
import json
import os
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time
import unittest
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
SWEEP = os.path.join(REPO, "scripts", "sweep.py")
ROVER_SIM = None  # set from argv
HAS_SCHEMA = False  # whether ROVER_SIM prints its parameter schema (--set help --json)
# Columns that measure the machine rather than the simulation.
TIMING_COLUMNS = {"wall_time_s", "real_time_factor", "mean_step_us", "run_wall_s"}
SPEEDS = ["0.2", "0.4"]
RADII = ["0.09", "0.1"]
DURATION = "1.5"


def sweep(*args, cwd=None):
    """Runs sweep.py; returns (exit status, stdout, stderr)."""
    proc = subprocess.run([sys.executable, SWEEP, "--rover-sim", ROVER_SIM] + list(args), capture_output=True,
                          text=True, cwd=cwd or REPO, timeout=600)
    return proc.returncode, proc.stdout, proc.stderr


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def processes_mentioning(text, exclude=()):
    """Pids of the live processes whose command line contains `text`."""
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) in exclude:
            continue
        try:
            with open(os.path.join("/proc", entry, "cmdline"), "rb") as f:
                cmdline = f.read().decode("utf-8", "replace")
        except OSError:
            continue
        if text in cmdline:
            pids.append(int(entry))
    return pids


def wait_for(predicate, seconds):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.1)
    return predicate()


def assert_spec_errors(test, run, cases):
    """Each (extra arguments, message) case: run(*extra) exits 2 with the message in one line on stderr."""
    for extra, message in cases:
        rc, _, err = run(*extra)
        test.assertEqual(rc, 2, "%s: %s" % (extra, err))
        test.assertIn(message, err, extra)
        test.assertEqual(len(err.strip().splitlines()), 1, err)


def process_group(pid):
    """The process group of a live process, or None (no such process, or a zombie: dead, not reaped yet)."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            state, _, group = f.read().rsplit(")", 1)[1].split()[:3]
        return None if state in ("Z", "X") else int(group)
    except (OSError, ValueError):
        return None


def stop_sweep(argv, children, signals):
    """Starts a sweep, waits until `children` rover_sim processes of it run, sends it `signals` (one a
    second). Returns (exit status, stderr, seconds from the first signal to its exit, pids still alive
    afterwards of its children's process groups)."""
    out = argv[argv.index("--out") + 1]
    proc = subprocess.Popen([sys.executable, SWEEP] + argv, cwd=REPO, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        def started():  # the children lead their own process groups
            leaders = [p for p in processes_mentioning(out, exclude=(proc.pid,)) if process_group(p) == p]
            return leaders if len(leaders) >= children else None
        groups = wait_for(started, 60)
        if not groups:
            raise AssertionError("the sweep did not start %d runs" % children)
        start = time.monotonic()
        for i, sig in enumerate(signals):
            if i:
                time.sleep(1.0)
            proc.send_signal(sig)
        _, err = proc.communicate(timeout=60)
        took = time.monotonic() - start
    finally:
        if proc.poll() is None:
            proc.kill()
    alive = [int(e) for e in os.listdir("/proc") if e.isdigit() and process_group(int(e)) in groups]
    return proc.returncode, err, took, alive


def grid_args(out):
    return ["--world", "flat.world", "--duration", DURATION, "--out", out, "--jobs", "2", "--quiet",
            "--param", "speed=" + ",".join(SPEEDS), "--param", "wheel_radius=" + ",".join(RADII)]


class SweepTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="sweep_test_")
        cls.out_a = os.path.join(cls.tmp, "a")
        cls.rc_a, cls.stdout_a, cls.stderr_a = sweep(*grid_args(cls.out_a))
        cls.rows_a = read_csv(os.path.join(cls.out_a, "results.csv"))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_every_run_is_a_row_with_its_parameters_and_summary(self):
        self.assertEqual(self.rc_a, 0, self.stderr_a)
        self.assertEqual(len(self.rows_a), 4)
        combos = sorted((r["speed"], r["wheel_radius"]) for r in self.rows_a)
        self.assertEqual(combos, sorted((s, w) for s in SPEEDS for w in RADII))
        for row in self.rows_a:
            self.assertEqual(row["status"], "ok")
            self.assertEqual(row["exit_code"], "0")
            self.assertEqual(row["seed"], "1")
            self.assertIn(row["outcome"], {"completed", "tipped_over", "stuck", "timeout"})
            self.assertEqual(row["world_name"], "flat")
            # 1.5 s at the world's 1 ms step
            self.assertAlmostEqual(float(row["sim_time_s"]), 1.5, places=6)
            self.assertEqual(int(row["steps"]), 1500)
            # the CSV carries the run's own summary file, final_pose flattened
            with open(os.path.join(self.out_a, "runs", row["run_id"], "summary.json")) as f:
                summary = json.load(f)
            self.assertEqual(float(row["distance_m"]), summary["distance_m"])
            self.assertEqual(float(row["final_pose_x"]), summary["final_pose"]["x"])
            self.assertEqual(float(row["final_pose_yaw"]), summary["final_pose"]["yaw"])
            self.assertEqual(float(row["min_stability_margin"]), summary["min_stability_margin"])

    def test_the_parameters_reach_the_simulator(self):
        # faster cruise speed -> farther in the same time; at the same speed the wheel size barely matters
        dist = {(r["speed"], r["wheel_radius"]): float(r["distance_m"]) for r in self.rows_a}
        for w in RADII:
            self.assertGreater(dist[("0.4", w)], dist[("0.2", w)] * 1.3)
        # the body rides higher on bigger wheels (spawned on its wheels): z differs by about 0.01 m
        z = {(r["speed"], r["wheel_radius"]): float(r["final_pose_z"]) for r in self.rows_a}
        self.assertAlmostEqual(z[("0.2", "0.1")] - z[("0.2", "0.09")], 0.01, delta=0.004)

    def test_same_grid_twice_gives_identical_rows_except_wall_time(self):
        out_b = os.path.join(self.tmp, "b")
        rc, _, err = sweep(*grid_args(out_b))
        self.assertEqual(rc, 0, err)
        rows_b = read_csv(os.path.join(out_b, "results.csv"))
        self.assertEqual(len(rows_b), len(self.rows_a))
        self.assertEqual(list(rows_b[0].keys()), list(self.rows_a[0].keys()))
        for ra, rb in zip(self.rows_a, rows_b):
            for col in ra:
                if col not in TIMING_COLUMNS:
                    self.assertEqual(ra[col], rb[col], "column %s of run %s" % (col, ra["run_id"]))

    def test_rerun_skips_runs_that_have_a_summary(self):
        out = os.path.join(self.tmp, "resume")
        rc, _, err = sweep(*grid_args(out))
        self.assertEqual(rc, 0, err)
        runs = sorted(os.listdir(os.path.join(out, "runs")))
        mtimes = {r: os.stat(os.path.join(out, "runs", r, "summary.json")).st_mtime_ns for r in runs}
        os.remove(os.path.join(out, "runs", runs[0], "summary.json"))
        rc, stdout, err = sweep(*grid_args(out))
        self.assertEqual(rc, 0, err)
        self.assertIn("1 ran now", stdout)
        for r in runs[1:]:
            self.assertEqual(os.stat(os.path.join(out, "runs", r, "summary.json")).st_mtime_ns, mtimes[r])
        self.assertTrue(os.path.isfile(os.path.join(out, "runs", runs[0], "summary.json")))
        self.assertEqual(len(read_csv(os.path.join(out, "results.csv"))), 4)

    def test_sigterm_stops_every_rover_sim_and_records_its_runs_as_interrupted(self):
        out = os.path.join(self.tmp, "stopped")
        rc, err, _, alive = stop_sweep(["--rover-sim", ROVER_SIM, "--world", "flat.world", "--duration", "3600",
                                        "--out", out, "--jobs", "2", "--quiet", "--param", "speed=0.1,0.2,0.3"],
                                       2, [signal.SIGTERM])
        self.assertEqual(rc, 128 + signal.SIGTERM, err)
        self.assertEqual(alive, [], "rover_sim processes outlived the sweep")
        self.assertIn("stopped by SIGTERM", err)
        rows = read_csv(os.path.join(out, "results.csv"))
        self.assertEqual(sorted(r["status"] for r in rows), ["interrupted", "interrupted", "missing"])
        for row in rows:
            if row["status"] == "interrupted":
                self.assertIn("stopped by SIGTERM", row["error"])

    def test_a_value_rover_sim_refuses_is_a_failed_row_with_exit_code_2(self):
        # with a parameter schema: a value within its range that this world cannot take (flat.world has no
        # <stairs>); without one, a value out of range, which only rover_sim checks then
        key, good, bad = ("step_height", None, "0.1") if HAS_SCHEMA else ("friction", "1.0", "-3")
        out = os.path.join(self.tmp, "fail")
        rc, _, err = sweep("--world", "flat.world", "--duration", "0.5", "--out", out, "--quiet",
                           "--param", "%s=%s" % (key, ",".join(v for v in (good, bad) if v)))
        self.assertEqual(rc, 1, "a sweep with a failed run exits 1: " + err)
        rows = {r[key]: r for r in read_csv(os.path.join(out, "results.csv"))}
        self.assertEqual(set(rows), {v for v in (good, bad) if v})
        if good:
            self.assertEqual(rows[good]["status"], "ok")
        self.assertEqual(rows[bad]["status"], "failed")
        self.assertEqual(rows[bad]["exit_code"], "2")
        self.assertEqual(rows[bad]["outcome"], "")
        self.assertIn(key, rows[bad]["stderr_tail"])

    def test_a_value_out_of_the_schema_is_a_spec_error_before_any_run(self):
        if not HAS_SCHEMA:
            self.skipTest("this rover_sim has no --set help --json")
        out = os.path.join(self.tmp, "out_of_range")
        rc, _, err = sweep("--world", "flat.world", "--out", out, "--param", "friction=1.0,-3",
                           "--param", "physics.iterations=10,20")
        self.assertEqual(rc, 2, err)
        self.assertIn("friction=-3: -3 is out of range [0, 100]", err)
        self.assertFalse(os.path.exists(out))
        assert_spec_errors(self, lambda *extra: sweep("--world", "flat.world", "--out", out, "--dry-run", *extra),
                           [(["--param", "physics.iterations=10.5"], "is not an integer"),
                            (["--set", "suspension.locked=2"], "out of range [0, 1]"),
                            (["--set", "arm.q=0,0,0"], "expected 5 comma-separated numbers"),
                            (["--param", "dt=0.001,0.05"], "(physics.dt: number, s,")])

    def test_emitted_parallel_and_slurm_files_have_one_valid_command_per_run(self):
        out = os.path.join(self.tmp, "cluster")
        jobs, sbatch = os.path.join(self.tmp, "jobs.txt"), os.path.join(self.tmp, "sweep.sbatch")
        rc, _, err = sweep(*grid_args(out), "--emit-parallel", jobs, "--emit-slurm", sbatch)
        self.assertEqual(rc, 0, err)
        self.assertFalse(os.path.exists(os.path.join(out, "results.csv")), "emitting must not run the sweep")
        with open(os.path.join(out, "sweep.json")) as f:
            manifest_ids = [r["id"] for r in json.load(f)["runs"]]
        self.assertEqual(len(manifest_ids), 4)
        with open(jobs) as f:
            lines = [line for line in f.read().splitlines() if line.strip()]
        self.assertEqual(len(lines), 4)
        for run_id in manifest_ids:
            self.assertEqual(sum(run_id in line for line in lines), 1)
        with open(sbatch) as f:
            script = f.read()
        self.assertIn("#SBATCH --array=0-3", script)
        self.assertIn("$SLURM_ARRAY_TASK_ID", script.replace("${SLURM_ARRAY_TASK_ID", "$SLURM_ARRAY_TASK_ID"))
        for line in lines:
            self.assertEqual(script.count(line), 1)
        for path in (jobs, sbatch):
            check = subprocess.run(["bash", "-n", path], capture_output=True, text=True)
            self.assertEqual(check.returncode, 0, check.stderr)

        # the Slurm script run as array task 2 runs exactly the third run, from any directory
        env = dict(os.environ, SLURM_ARRAY_TASK_ID="2", PATH=os.path.dirname(sys.executable) + os.pathsep
                   + os.environ.get("PATH", ""))
        task = subprocess.run(["bash", sbatch], capture_output=True, text=True, cwd=self.tmp, env=env, timeout=300)
        self.assertEqual(task.returncode, 0, task.stderr)
        done = [i for i in manifest_ids if os.path.isfile(os.path.join(out, "runs", i, "summary.json"))]
        self.assertEqual(done, [manifest_ids[2]])
        # the job list, line by line, runs the rest; then --aggregate makes the same rows as a local sweep
        for line in lines:
            job = subprocess.run(["bash", "-c", line], capture_output=True, text=True, cwd=self.tmp, env=env,
                                 timeout=300)
            self.assertEqual(job.returncode, 0, job.stderr)
        rc, _, err = sweep("--out", out, "--aggregate")
        self.assertEqual(rc, 0, err)
        rows = read_csv(os.path.join(out, "results.csv"))
        for ra, rb in zip(self.rows_a, rows):
            for col in ("run_id", "status", "outcome", "distance_m", "final_pose_x"):
                self.assertEqual(ra[col], rb[col])

    def test_aggregate_before_the_cluster_ran_lists_every_run_as_missing(self):
        out = os.path.join(self.tmp, "pending")
        rc, _, err = sweep(*grid_args(out), "--emit-parallel", os.path.join(self.tmp, "pending.txt"))
        self.assertEqual(rc, 0, err)
        rc, _, err = sweep("--out", out, "--aggregate")
        self.assertEqual(rc, 1)
        rows = read_csv(os.path.join(out, "results.csv"))
        self.assertEqual([r["status"] for r in rows], ["missing"] * 4)

    def test_range_and_seeds_expand_inclusively(self):
        rc, stdout, err = sweep("--world", "flat.world", "--out", os.path.join(self.tmp, "dry"), "--dry-run",
                                "--range", "wheel_radius=0.08:0.12:0.02", "--seeds", "3:4")
        self.assertEqual(rc, 0, err)
        cmds = stdout.splitlines()
        self.assertEqual(len(cmds), 6)
        radii = sorted({c.split("wheel_radius=")[1].split()[0] for c in cmds})
        self.assertEqual(radii, ["0.08", "0.1", "0.12"])
        self.assertEqual(sorted(c.split("--seed ")[1].split()[0] for c in cmds), ["3", "3", "3", "4", "4", "4"])

    def test_spec_file_json_and_toml_give_the_same_runs(self):
        js = os.path.join(self.tmp, "spec.json")
        tm = os.path.join(self.tmp, "spec.toml")
        with open(js, "w") as f:
            json.dump({"world": "flat.world", "duration": 2, "seeds": [1, 2],
                       "params": {"speed": [0.1, 0.2], "step_height": {"start": 0.1, "stop": 0.2, "step": 0.05}}}, f)
        with open(tm, "w") as f:
            f.write('world = "flat.world"\nduration = 2\nseeds = [1, 2]\n[params]\nspeed = [0.1, 0.2]\n'
                    'step_height = "0.1:0.2:0.05"\n')
        outs = []
        for spec in (js, tm):
            rc, stdout, err = sweep("--spec", spec, "--out", os.path.join(self.tmp, "spec"), "--dry-run")
            self.assertEqual(rc, 0, err)
            outs.append(stdout.splitlines())
        self.assertEqual(len(outs[0]), 2 * 3 * 2)
        self.assertEqual(outs[0], outs[1])

    def test_bad_specs_exit_2_with_a_message(self):
        bad_json = os.path.join(self.tmp, "bad.json")
        with open(bad_json, "w") as f:
            f.write('{"world": "flat.world",\n "params": {"speed": [0.1,]}}\n')
        cases = [
            (["--param", "sped=0.1,0.2"], "unknown grid key 'sped'"),
            (["--range", "speed=0.1:0.5"], "start:stop:step"),
            (["--range", "speed=0.5:0.1:0.1"], "does not go"),
            (["--param", "speed=0.1,,0.2"], "empty value"),
            (["--seeds", "1,x"], "seed 'x'"),
            (["--world", "no_such.world"], "not found"),
            (["--spec", bad_json], "bad.json:2: invalid JSON"),
            (["--param", "seed=1,2"], "--seeds"),
            (["--param", "gen.wheel.radius=0.1,0.11"], "needs the rover it changes: --rover-preset"),
            (["--rover-preset", "no_such_rover"], "rover preset 'no_such_rover' not found (presets: "),
            (["--rover-preset", "paper", "--rover-params", bad_json], "not both"),
            (["--rover-preset", "paper", "--param", "rover=osr,msl"], "exclude each other"),
        ]
        def run(*extra):
            world = [] if "--world" in extra or "--spec" in extra else ["--world", "flat.world"]
            return sweep("--out", os.path.join(self.tmp, "bad"), "--dry-run", *extra, *world)
        assert_spec_errors(self, run, cases)


def wheel_radii(urdf):
    """The collision cylinder radius of every wheel link of a URDF."""
    radii = []
    for link in ET.parse(urdf).getroot().iter("link"):
        if link.get("name", "").startswith("wheel_"):
            radii += [float(c.get("radius")) for col in link.iter("collision") for c in col.iter("cylinder")]
    return radii


class GeneratedRoverTest(unittest.TestCase):
    """gen.KEY grid keys: one generated rover per parameter set, given to rover_sim as --rover."""

    GOOD = ["0.1", "0.11"]
    BAD = "-1"

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="sweep_gen_")
        cls.out = os.path.join(cls.tmp, "gen")
        cls.args = ["--world", "flat.world", "--duration", "1", "--out", cls.out, "--jobs", "2", "--quiet",
                    "--rover-preset", "paper", "--seeds", "1,2",
                    "--param", "gen.wheel.radius=" + ",".join(cls.GOOD + [cls.BAD])]
        cls.rc, _, cls.err = sweep(*cls.args)
        cls.rows = read_csv(os.path.join(cls.out, "results.csv"))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def rovers(self):
        return sorted(os.listdir(os.path.join(self.out, "rovers")))

    def test_each_parameter_set_is_one_rover_with_the_grids_wheel_radius(self):
        self.assertEqual(self.rc, 1, "the bad value's rows fail the sweep: " + self.err)
        self.assertEqual(len(self.rows), 6)
        good = [r for r in self.rows if r["gen.wheel.radius"] in self.GOOD]
        self.assertEqual(len(good), 4)
        self.assertEqual(len(self.rovers()), 2, "one rover per radius, shared by both seeds")
        by_radius = {}
        for row in good:
            self.assertEqual(row["status"], "ok", row["error"])
            urdf = os.path.join(self.out, row["rover"])
            by_radius.setdefault(row["gen.wheel.radius"], set()).add(urdf)
            self.assertEqual(wheel_radii(urdf), [float(row["gen.wheel.radius"])] * 6)
            with open(os.path.join(os.path.dirname(os.path.dirname(urdf)), "params.json")) as f:
                self.assertEqual(json.load(f), {"source": "paper", "set": ["wheel.radius=" + row["gen.wheel.radius"]]})
        self.assertEqual({k: len(v) for k, v in by_radius.items()}, {r: 1 for r in self.GOOD})
        a, b = (next(iter(by_radius[r])) for r in self.GOOD)
        self.assertNotEqual(a, b)
        with open(a) as fa, open(b) as fb:
            self.assertNotEqual(fa.read(), fb.read())

    def test_rover_sim_drives_the_generated_urdf(self):
        # each run's command names its rover, and the rover stands on its wheels: the body's height over
        # the ground differs between the two rovers by the difference of their wheel radii
        z = {}
        for row in self.rows:
            if row["status"] != "ok":
                continue
            with open(os.path.join(self.out, "runs", row["run_id"], "result.json")) as f:
                argv = json.load(f)["argv"]
            self.assertEqual(argv[argv.index("--rover") + 1], os.path.join(self.out, row["rover"]))
            z[(row["gen.wheel.radius"], row["seed"])] = float(row["final_pose_z"])
        for seed in ("1", "2"):
            self.assertAlmostEqual(z[("0.11", seed)] - z[("0.1", seed)], 0.01, delta=0.004)

    def test_a_value_the_generator_refuses_is_a_failed_row_with_its_message(self):
        bad = [r for r in self.rows if r["gen.wheel.radius"] == self.BAD]
        self.assertEqual(len(bad), 2)
        for row in bad:
            self.assertEqual(row["status"], "failed")
            self.assertEqual(row["exit_code"], "2")
            self.assertEqual(row["outcome"], "")
            self.assertIn("generate_rover: wheel.radius = -1: must be positive", row["error"])
            self.assertIn("generate_rover: wheel.radius = -1: must be positive", row["stderr_tail"])
        self.assertFalse(any(name.count(".part") for name in self.rovers()), "no half-written rover is left")

    def test_resume_does_not_regenerate(self):
        urdfs = [os.path.join(self.out, "rovers", h, "urdf", "rover.urdf") for h in self.rovers()]
        mtimes = [os.stat(u).st_mtime_ns for u in urdfs]
        rc, stdout, err = sweep(*self.args[:-2] + ["--param", "gen.wheel.radius=" + ",".join(self.GOOD)])
        self.assertEqual(rc, 0, err)
        self.assertIn("0 ran now", stdout)
        # a new seed runs again but reuses the rovers
        rc, stdout, err = sweep(*[a if a != "1,2" else "1,2,3" for a in self.args[:-2]],
                                "--param", "gen.wheel.radius=" + ",".join(self.GOOD))
        self.assertEqual(rc, 0, err)
        self.assertIn("2 ran now", stdout)
        self.assertEqual([os.stat(u).st_mtime_ns for u in urdfs], mtimes)
        self.assertEqual(len(self.rovers()), 2)


class FailureModesTest(unittest.TestCase):
    """Failures the real rover_sim does not make on demand, from a fake rover_sim."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="sweep_fake_")
        self.fake = os.path.join(self.tmp, "fake_rover_sim")
        with open(self.fake, "w") as f:
            f.write("""#!/bin/bash
# prints the --set keys like rover_sim; then behaves as the 'mode' --set value says
if [ "$1 $2" = "--set help" ]; then printf '  mode                 what to do\\n'; exit 0; fi
summary=""; mode=""
while [ $# -gt 0 ]; do
  case "$1" in --summary) summary="$2"; shift ;; --set) mode="${2#mode=}"; shift ;; esac; shift
done
case "$mode" in
  sleep) sleep 30 ;;
  stubborn) trap '' TERM; sleep 30 ;;
  interrupted) echo '{"outcome": "timeout", "interrupted": true, "distance_m": 0.5}' > "$summary"; exit 130 ;;
  nosummary) echo "finished without a summary" >&2 ;;
  badjson) echo '{"outcome": "completed", ' > "$summary" ;;
  crash) echo '{"outcome": "diverged", "distance_m": 1.5}' > "$summary"; echo "NaN in body 3" >&2; exit 1 ;;
  *) echo '{"outcome": "completed", "distance_m": 2.0, "final_pose": {"x": 2.0}}' > "$summary" ;;
esac
""")
        os.chmod(self.fake, os.stat(self.fake).st_mode | stat.S_IXUSR)
        self.world = os.path.join(REPO, "worlds", "flat.world")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_timeout_missing_and_invalid_summary_and_crash_are_rows(self):
        out = os.path.join(self.tmp, "out")
        proc = subprocess.run([sys.executable, SWEEP, "--rover-sim", self.fake, "--world", self.world, "--out", out,
                               "--quiet", "--timeout", "1", "--param", "mode=ok,sleep,nosummary,badjson,crash"],
                              capture_output=True, text=True, timeout=120)
        self.assertEqual(proc.returncode, 1, proc.stderr)
        rows = {r["mode"]: r for r in read_csv(os.path.join(out, "results.csv"))}
        self.assertEqual(rows["ok"]["status"], "ok")
        self.assertEqual(float(rows["ok"]["final_pose_x"]), 2.0)
        self.assertEqual(rows["sleep"]["status"], "timeout")
        self.assertLess(float(rows["sleep"]["run_wall_s"]), 10.0)
        self.assertEqual(rows["nosummary"]["status"], "failed")
        self.assertEqual(rows["nosummary"]["exit_code"], "0")
        self.assertIn("no summary", rows["nosummary"]["error"])
        self.assertIn("finished without a summary", rows["nosummary"]["stderr_tail"])
        self.assertEqual(rows["badjson"]["status"], "failed")
        self.assertIn("invalid summary", rows["badjson"]["error"])
        # exit 1 with a summary: the row keeps both the failure and what the summary says
        self.assertEqual(rows["crash"]["status"], "failed")
        self.assertEqual(rows["crash"]["exit_code"], "1")
        self.assertEqual(rows["crash"]["outcome"], "diverged")
        self.assertEqual(float(rows["crash"]["distance_m"]), 1.5)
        self.assertIn("NaN in body 3", rows["crash"]["stderr_tail"])

    def test_an_interrupted_run_is_a_failure_and_runs_again_on_resume(self):
        out = os.path.join(self.tmp, "interrupted")
        args = [sys.executable, SWEEP, "--rover-sim", self.fake, "--world", self.world, "--out", out, "--quiet",
                "--param", "mode=ok,interrupted"]
        first = subprocess.run(args, capture_output=True, text=True, timeout=60)
        self.assertEqual(first.returncode, 1, first.stderr)
        rows = {r["mode"]: r for r in read_csv(os.path.join(out, "results.csv"))}
        self.assertEqual(rows["ok"]["status"], "ok")
        self.assertEqual(rows["interrupted"]["status"], "interrupted")
        self.assertIn('"interrupted": true', rows["interrupted"]["error"])
        self.assertEqual(float(rows["interrupted"]["distance_m"]), 0.5, "the summary is kept in the row")
        ok_summary = os.path.join(out, "runs", rows["ok"]["run_id"], "summary.json")
        ok_mtime = os.stat(ok_summary).st_mtime_ns
        again = subprocess.run(args, capture_output=True, text=True, timeout=60)
        self.assertEqual(again.returncode, 1, again.stderr)
        self.assertIn("1 ran now", again.stdout)
        self.assertEqual(os.stat(ok_summary).st_mtime_ns, ok_mtime)
        # without the run's result (a cluster run that died), the summary alone makes the row interrupted
        os.remove(os.path.join(out, "runs", rows["interrupted"]["run_id"], "result.json"))
        agg = subprocess.run([sys.executable, SWEEP, "--out", out, "--aggregate"], capture_output=True, text=True,
                             timeout=60)
        self.assertEqual(agg.returncode, 1, agg.stderr)
        rows = {r["mode"]: r for r in read_csv(os.path.join(out, "results.csv"))}
        self.assertEqual(rows["interrupted"]["status"], "interrupted")

    def test_a_second_signal_kills_runs_that_ignore_sigterm(self):
        out = os.path.join(self.tmp, "stubborn")
        rc, err, took, alive = stop_sweep(["--rover-sim", self.fake, "--world", self.world, "--out", out, "--quiet",
                                           "--jobs", "2", "--param", "mode=stubborn,sleep"], 2,
                                          [signal.SIGTERM, signal.SIGTERM])
        self.assertEqual(rc, 128 + signal.SIGTERM, err)
        self.assertEqual(alive, [])
        self.assertLess(took, 8.0, "the second signal must not wait for the 10 s grace")
        rows = {r["mode"]: r for r in read_csv(os.path.join(out, "results.csv"))}
        self.assertEqual(rows["stubborn"]["status"], "interrupted")
        self.assertEqual(rows["stubborn"]["exit_code"], str(-signal.SIGKILL))
        self.assertEqual(rows["sleep"]["status"], "interrupted")

    def test_resume_warns_when_the_summaries_come_from_another_build(self):
        out = os.path.join(self.tmp, "stale")
        args = [sys.executable, SWEEP, "--world", self.world, "--out", out, "--quiet", "--param", "mode=ok,other"]
        first = subprocess.run(args + ["--rover-sim", self.fake], capture_output=True, text=True, timeout=60)
        self.assertEqual(first.returncode, 0, first.stderr)
        self.assertNotIn("another rover_sim build", first.stderr)
        same = subprocess.run(args + ["--rover-sim", self.fake], capture_output=True, text=True, timeout=60)
        self.assertNotIn("another rover_sim build", same.stderr)
        rebuilt = os.path.join(self.tmp, "fake_rover_sim_rebuilt")
        with open(self.fake) as src, open(rebuilt, "w") as dst:
            dst.write(src.read() + "# rebuilt\n")
        os.chmod(rebuilt, 0o755)
        again = subprocess.run(args + ["--rover-sim", rebuilt], capture_output=True, text=True, timeout=60)
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn("2 of the skipped runs were made by another rover_sim build", again.stderr)


class SchemaTest(unittest.TestCase):
    """Grid values checked against the parameter schema of `rover_sim --set help --json`, from a fake
    rover_sim that prints one row of each type."""

    SCHEMA = {"parameters": [
        {"key": "physics.dt", "type": "number", "unit": "s", "default": 0.001, "min": 1e-05, "max": 0.002,
         "applies_to": "", "help": "physics step"},
        {"key": "friction", "type": "number", "unit": "", "default": 1.0, "min": 0.0, "max": 10.0,
         "applies_to": "", "help": "wheel friction"},
        {"key": "rocks.count", "type": "integer", "unit": "", "default": None, "min": 0, "max": 1000,
         "applies_to": "rocks", "help": "number of rocks"},
        {"key": "suspension.locked", "type": "boolean", "unit": "", "default": 0, "min": 0, "max": 1,
         "applies_to": "", "help": "rigid suspension"},
        {"key": "arm.q", "type": "list", "unit": "rad", "default": 0, "min": -2.6, "max": 2.6, "count": 5,
         "applies_to": "", "help": "initial arm joints"}]}

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="sweep_schema_")
        self.fake = os.path.join(self.tmp, "fake_rover_sim")
        with open(os.path.join(self.tmp, "schema.json"), "w") as f:
            json.dump(self.SCHEMA, f)
        with open(self.fake, "w") as f:
            f.write('#!/bin/sh\n[ "$1 $2 $3" = "--set help --json" ] && exec cat "$(dirname "$0")/schema.json"\n'
                    'exit 3\n')
        os.chmod(self.fake, 0o755)

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def dry_run(self, *args):
        proc = subprocess.run([sys.executable, SWEEP, "--rover-sim", self.fake, "--world", "flat.world", "--out",
                               os.path.join(self.tmp, "out"), "--dry-run"] + list(args),
                              capture_output=True, text=True, cwd=REPO, timeout=60)
        return proc.returncode, proc.stdout, proc.stderr

    def test_values_within_the_schema_pass(self):
        rc, stdout, err = self.dry_run("--range", "friction=0:10:5", "--param", "rocks.count=0,1000",
                                       "--param", "suspension.locked=0,1", "--set", "arm.q=0,-2.6,2.6,0.5,1e-3",
                                       "--set", "physics.dt=0.002", "--param", "dt=1e-5,0.001")
        self.assertEqual(rc, 0, err)
        self.assertEqual(len(stdout.splitlines()), 3 * 2 * 2 * 2)

    def test_values_outside_the_schema_are_spec_errors(self):
        cases = [
            (["--param", "friction=1,-3"], "friction=-3: -3 is out of range [0, 10] (friction: number, wheel friction"),
            (["--param", "friction=1e400"], "not a number"),
            (["--param", "friction=nan"], "not a number"),
            (["--range", "friction=8:12:2"], "friction=12: 12 is out of range [0, 10]"),
            (["--param", "rocks.count=2.5"], "rocks.count=2.5: '2.5' is not an integer"),
            (["--param", "rocks.count=1001"], "out of range [0, 1000]"),
            (["--param", "suspension.locked=0,2"], "suspension.locked=2"),
            (["--param", "suspension.locked=0.5"], "'0.5' is not 0 or 1"),
            (["--set", "arm.q=0,0,0,0"], "arm.q=0,0,0,0: expected 5 comma-separated numbers, got 4"),
            (["--set", "arm.q=0,0,0,0,3"], "3 is out of range [-2.6, 2.6] (arm.q: list, rad, initial arm joints"),
            (["--set", "arm.q=0,0,x,0,0"], "'x' is not a number"),
            (["--set", "physics.dt=0.01"], "physics.dt=0.01: 0.01 is out of range [1e-05, 0.002]"),
            (["--param", "dt=0.001,0.01"], "dt=0.01: 0.01 is out of range [1e-05, 0.002] (physics.dt"),
        ]
        assert_spec_errors(self, self.dry_run, cases)

    def test_a_bad_value_stops_the_sweep_before_any_run(self):
        out = os.path.join(self.tmp, "not_run")
        proc = subprocess.run([sys.executable, SWEEP, "--rover-sim", self.fake, "--world", "flat.world", "--out", out,
                               "--param", "friction=0.5,11"], capture_output=True, text=True, cwd=REPO, timeout=60)
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertFalse(os.path.exists(out), "nothing is written for a bad spec")


class FindRoverSimTest(unittest.TestCase):
    """sweep.py without --rover-sim or ROVER_SIM, run from a copy of the repository's layout with the
    builds that scripts/demo.sh (build/release), scripts/test.sh (build/test) and .ci/run (build/ci) make."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="sweep_find_")
        os.makedirs(os.path.join(self.tmp, "scripts"))
        self.sweep = os.path.join(self.tmp, "scripts", "sweep.py")
        shutil.copy(SWEEP, self.sweep)
        # and the grid code it shares with the Python package
        os.makedirs(os.path.join(self.tmp, "python", "mobmanip"))
        shutil.copy(os.path.join(REPO, "python", "mobmanip", "sweep_grid.py"), os.path.join(self.tmp, "python", "mobmanip"))
        os.makedirs(os.path.join(self.tmp, "empty_path"))
        # no rover_sim on PATH either
        self.env = {k: v for k, v in os.environ.items() if k != "ROVER_SIM"}
        self.env["PATH"] = os.path.join(self.tmp, "empty_path")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def build(self, name):
        path = os.path.join(self.tmp, "build", name, "apps", "rover_sim", "rover_sim")
        os.makedirs(os.path.dirname(path))
        return path

    def dry_run(self, env=None):
        return subprocess.run([sys.executable, self.sweep, "--world", os.path.join(REPO, "worlds", "flat.world"),
                               "--out", os.path.join(self.tmp, "out"), "--dry-run", "--param", "speed=0.1,0.2"],
                              capture_output=True, text=True, cwd=self.tmp, env=env or self.env, timeout=60)

    def test_finds_the_build_of_scripts_test_sh(self):
        path = self.build("test")
        os.symlink(ROVER_SIM, path)
        proc = self.dry_run()
        self.assertEqual(proc.returncode, 0, proc.stderr)
        commands = proc.stdout.splitlines()
        self.assertEqual(len(commands), 2)
        for command in commands:
            self.assertEqual(command.split()[0], path)
        self.assertIn("sweep: rover_sim: build/test/apps/rover_sim/rover_sim (the only build found; "
                      "set ROVER_SIM to choose)", proc.stderr)

    def test_the_newest_build_wins_and_rover_sim_chooses(self):
        fake = "#!/bin/sh\nprintf '  speed                    cruise speed\\n'\n"
        now = time.time()
        paths = {}
        for name, age in (("release", 100), ("ci", 0), ("test", 50)):
            paths[name] = self.build(name)
            with open(paths[name], "w") as f:
                f.write(fake)
            os.chmod(paths[name], 0o755)
            os.utime(paths[name], (now - age, now - age))
        proc = self.dry_run()
        self.assertEqual(proc.returncode, 0, proc.stderr)
        self.assertEqual(proc.stdout.split()[0], paths["ci"])
        self.assertIn("sweep: rover_sim: build/ci/apps/rover_sim/rover_sim (newest of 3 builds", proc.stderr)
        proc = self.dry_run(env=dict(self.env, ROVER_SIM=paths["release"]))
        self.assertEqual(proc.returncode, 0, proc.stderr)
        self.assertEqual(proc.stdout.split()[0], paths["release"])
        self.assertIn("(from ROVER_SIM)", proc.stderr)

    def test_no_build_is_an_error_naming_the_ways_to_give_one(self):
        proc = self.dry_run()
        self.assertEqual(proc.returncode, 2)
        self.assertIn("cannot find rover_sim", proc.stderr)
        self.assertIn("ROVER_SIM", proc.stderr)


if __name__ == "__main__":
    if len(sys.argv) < 2 or not os.access(sys.argv[1], os.X_OK):
        sys.stderr.write("usage: sweep_test.py PATH/TO/rover_sim\n")
        sys.exit(2)
    ROVER_SIM = os.path.abspath(sys.argv.pop(1))
    try:
        json.loads(subprocess.run([ROVER_SIM, "--set", "help", "--json"], capture_output=True, text=True,
                                  timeout=60).stdout)["parameters"]
        HAS_SCHEMA = True
    except (ValueError, KeyError, TypeError):
        pass
    unittest.main(verbosity=2)
