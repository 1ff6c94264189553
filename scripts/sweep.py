#!/usr/bin/env python3
"""Run rover_sim over a parameter grid, locally in parallel or through GNU parallel / Slurm.

Every grid point and seed is one independent rover_sim process with its own summary JSON (and, with
--telemetry, its own telemetry CSV) in OUT/runs/<run id>/. The results of all runs are combined into one
CSV with one row per run; a run that fails (non-zero exit, missing or invalid summary, timeout) is a row
too, with its exit code and the tail of its stderr. Python 3 standard library only.
"""

import argparse
import concurrent.futures
import csv
import glob
import hashlib
import itertools
import json
import math
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import threading
import time

MANIFEST = "sweep.json"
RESULT_FILE = "result.json"
SUMMARY_FILE = "summary.json"
TELEMETRY_FILE = "telemetry.csv"
STDERR_FILE = "stderr.txt"
STDERR_TAIL_CHARS = 400
INTERRUPTED_ERROR = 'rover_sim was interrupted ("interrupted": true in its summary)'
# Keys a grid may vary that are rover_sim options rather than --set keys.
OPTION_KEYS = ("world", "duration", "dt", "rover")
# Grid keys with this prefix are parameters of scripts/generate_rover.py (gen.wheel.radius -> its --set
# wheel.radius): each distinct set of them is one generated rover in OUT/rovers/<hash>/.
GEN_PREFIX = "gen."
ROVERS_DIR = "rovers"
ROVER_URDF = os.path.join("urdf", "rover.urdf")
ROVER_PARAMS_FILE = "params.json"
GENERATOR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "generate_rover.py")

EXAMPLES = """\
examples:
  # 2 x 3 grid on the stairs world, 2 seeds, 12 runs on all cores; CSV in out/climb/results.csv
  scripts/sweep.py --world stairs.world --duration 30 --out out/climb \\
      --param speed=0.1,0.3 --range step_height=0.10:0.20:0.05 --seeds 1,2

  # the same from a spec file (JSON, or TOML with [params]); --telemetry keeps a CSV per run
  scripts/sweep.py --spec climb.json --out out/climb --telemetry

  # cluster: write the job list and a Slurm array script, run them, then aggregate
  scripts/sweep.py --spec climb.json --out out/climb --emit-parallel out/climb/jobs.txt \\
      --emit-slurm out/climb/sweep.sbatch
  parallel -j 8 < out/climb/jobs.txt        # or: sbatch out/climb/sweep.sbatch
  scripts/sweep.py --out out/climb --aggregate

  # generated rovers: the paper preset with three wheel radii, one URDF each in out/wheels/rovers/<hash>/
  scripts/sweep.py --world stairs.world --out out/wheels --rover-preset paper \\
      --param gen.wheel.radius=0.08,0.10,0.12 --set gen.wheel.tread_radius=0.07 --param speed=0.1,0.3

spec file (JSON):
  {"world": "stairs.world", "duration": 30, "seeds": [1, 2],
   "params": {"speed": [0.1, 0.3], "step_height": {"start": 0.10, "stop": 0.20, "step": 0.05}},
   "set": {"friction": 1.0}, "telemetry": false, "timeout": 300}
spec file (TOML, same keys):
  world = "stairs.world"
  seeds = [1, 2]
  [params]
  speed = [0.1, 0.3]
  step_height = "0.10:0.20:0.05"

grid keys: any rover_sim --set key (rover_sim --set help), or world, duration, dt, rover (rover_sim
--rover: a URDF or a preset name), or gen.KEY: parameter KEY of scripts/generate_rover.py (its --set
keys, e.g. gen.wheel.radius, gen.layout.track, gen.arm.joints.2.effort; values as JSON) applied to
--rover-preset NAME or --rover-params FILE (spec: rover_preset, rover_params). Each distinct set of
gen.KEY values is generated once into OUT/rovers/<hash>/ (urdf/rover.urdf, meshes/, params.json) and
given to rover_sim as --rover; a set the generator refuses is a failed row with its message. Every other
value is checked before any run against rover_sim's parameter schema (rover_sim --set help --json: type, range,
list length; dt against physics.dt); a value it refuses is a spec error. A range
start:stop:step includes stop when it lies on the grid. Seeds: a list 1,2,3 or a range 1:5 (inclusive).
Runs whose summary exists are skipped (resume); --force runs them again. A run rover_sim ended early
("interrupted": true in its summary) counts as failed and runs again.
SIGTERM, SIGINT (Ctrl-C) or SIGHUP stops the sweep: no new run starts, each running rover_sim gets
SIGTERM (SIGKILL after 10 s or at a second signal), the stopped runs become rows with status
interrupted, the CSV is written, and the same command resumes.
rover_sim: --rover-sim, else $ROVER_SIM, else the most recently built of the repository's builds
(build/*/apps/rover_sim/rover_sim: build/release from scripts/demo.sh, build/test from scripts/test.sh,
build/ci from .ci/run; also build/, build-release/, out/build/), else rover_sim on PATH.
exit status: 0 every run succeeded; 1 some runs failed (they are rows of the CSV); 2 bad spec or options;
128+N stopped by signal N (130 SIGINT, 143 SIGTERM, 129 SIGHUP).
"""


def _load_grid_module():
    """python/mobmanip/sweep_grid.py, the grid and table code this tool shares with the Python package."""
    import importlib.util
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python", "mobmanip", "sweep_grid.py")
    spec = importlib.util.spec_from_file_location("mobmanip_sweep_grid", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_grid = _load_grid_module()
SpecError = _grid.SpecError
format_number, parse_range, parse_values, scalar_text = (_grid.format_number, _grid.parse_range, _grid.parse_values,
                                                         _grid.scalar_text)
slug, flatten_summary = _grid.slug, _grid.flatten_summary


def repo_root():
    """The repository this script belongs to (scripts/..)."""
    return os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


# ----------------------------------------------------------------------------------------------- spec


def parse_seeds(value, where):
    """Seeds from '1,2,3', '1:5' (inclusive), a list or an int."""
    if isinstance(value, int) and not isinstance(value, bool):
        values = [value]
    elif isinstance(value, list):
        values = value
    elif isinstance(value, str):
        text = value.strip()
        m = re.fullmatch(r"(\d+):(\d+)", text)
        if m:
            lo, hi = int(m.group(1)), int(m.group(2))
            if hi < lo:
                raise SpecError("%s: seed range %s is empty" % (where, text))
            values = list(range(lo, hi + 1))
        else:
            values = [v.strip() for v in text.split(",")]
    else:
        raise SpecError("%s: seeds must be a list, an integer or 'a:b', got %r" % (where, value))
    seeds = []
    for v in values:
        try:
            s = int(v)
        except (TypeError, ValueError):
            raise SpecError("%s: seed '%s' is not a non-negative integer" % (where, v)) from None
        if isinstance(v, (float, bool)) or s < 0:
            raise SpecError("%s: seed '%s' is not a non-negative integer" % (where, v))
        seeds.append(s)
    if len(set(seeds)) != len(seeds):
        raise SpecError("%s: repeated seed in %s" % (where, values))
    return seeds


def load_spec_file(path):
    """A spec file as a dict: JSON (.json) or TOML (anything else, via tomllib)."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise SpecError("%s: cannot read the spec file (%s)" % (path, e.strerror)) from None
    if path.endswith(".json"):
        try:
            spec = json.loads(data.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError) as e:
            line = getattr(e, "lineno", 1)
            raise SpecError("%s:%d: invalid JSON (%s)" % (path, line, getattr(e, "msg", e))) from None
    else:
        try:
            import tomllib
        except ImportError:
            raise SpecError("%s: TOML specs need Python 3.11 (tomllib); use a .json spec" % path) from None
        try:
            spec = tomllib.loads(data.decode("utf-8"))
        except (UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
            raise SpecError("%s: invalid TOML (%s)" % (path, e)) from None
    if not isinstance(spec, dict):
        raise SpecError("%s: the spec must be an object/table at the top level" % path)
    allowed = {"world", "duration", "dt", "seeds", "params", "set", "telemetry", "timeout", "rover_preset",
               "rover_params"}
    unknown = sorted(set(spec) - allowed)
    if unknown:
        raise SpecError("%s: unknown spec key '%s' (allowed: %s)" % (path, unknown[0], ", ".join(sorted(allowed))))
    for k in ("params", "set"):
        if k in spec and not isinstance(spec[k], dict):
            raise SpecError("%s: '%s' must be an object/table of key -> values" % (path, k))
    return spec


def split_assignment(text, option):
    if "=" not in text:
        raise SpecError("%s '%s': expected KEY=VALUES" % (option, text))
    key, value = text.split("=", 1)
    key = key.strip()
    if not key:
        raise SpecError("%s '%s': empty key" % (option, text))
    return key, value.strip()


def build_grid(args, schema):
    """The sweep from the spec file and the command line (the command line wins): a dict with world,
    duration, dt, seeds, params (ordered key -> value strings), fixed sets, telemetry, timeout. `schema`
    (rover_sim_parameters) decides which keys exist and which values rover_sim takes."""
    spec = load_spec_file(args.spec) if args.spec else {}
    where = args.spec or "command line"
    params = {}
    for key, value in spec.get("params", {}).items():
        params[key] = parse_values(key, value, where)
    for text in args.param:
        key, value = split_assignment(text, "--param")
        values = [v.strip() for v in value.split(",")]
        if any(not v for v in values):
            raise SpecError("--param %s: empty value in '%s'" % (key, value))
        params[key] = values
    for text in args.range:
        key, value = split_assignment(text, "--range")
        params[key] = parse_range(value, "--range %s" % key)
    fixed = {}
    for key, value in spec.get("set", {}).items():
        values = parse_values(key, value, where)
        if len(values) != 1:
            raise SpecError("%s: 'set' key '%s' takes one value (vary it under 'params')" % (where, key))
        fixed[key] = values[0]
    for text in args.set:
        key, value = split_assignment(text, "--set")
        fixed[key] = value

    for key in list(params) + list(fixed):
        if key == "seed" or key == "seeds":
            raise SpecError("'%s' is not a grid key: give seeds with --seeds or the spec's 'seeds'" % key)
        if is_generator_key(key):
            if not key[len(GEN_PREFIX):] or key.endswith("."):
                raise SpecError("grid key '%s': expected %sKEY, KEY a dotted parameter of generate_rover.py "
                                "(e.g. %swheel.radius)" % (key, GEN_PREFIX, GEN_PREFIX))
        elif key not in OPTION_KEYS and schema is not None and key not in schema:
            raise SpecError("unknown grid key '%s': not a rover_sim --set key (known: %s) nor one of %s, nor "
                            "a generator key %sKEY" % (key, ", ".join(sorted(schema)), ", ".join(OPTION_KEYS),
                                                         GEN_PREFIX))
    if schema is not None:
        for key, values in list(params.items()) + [(k, [v]) for k, v in fixed.items()]:
            if is_generator_key(key):
                continue  # the generator checks its own values; a value it refuses is a failed row
            # --dt takes the range of physics.dt
            check_values(key, values, schema.get("physics.dt" if key == "dt" else key))
    both = sorted(set(params) & set(fixed))
    if both:
        raise SpecError("key '%s' is both a grid parameter and a fixed --set" % both[0])

    world = args.world if args.world is not None else spec.get("world")
    if "world" in fixed:
        world = fixed.pop("world")
    if world is None and "world" not in params:
        raise SpecError("no world: give --world, the spec's 'world', or vary 'world' in the grid")
    duration = args.duration if args.duration is not None else spec.get("duration")
    if "duration" in fixed:
        duration = fixed.pop("duration")
    dt = spec.get("dt")
    if "dt" in fixed:
        dt = fixed.pop("dt")
    for name, v in (("duration", duration), ("dt", dt)):
        if v is not None:
            try:
                ok = float(v) > 0 and math.isfinite(float(v))
            except (TypeError, ValueError):
                ok = False
            if not ok:
                raise SpecError("%s must be a positive number of seconds, got %r" % (name, v))
    if dt is not None and schema is not None:
        check_values("dt", [scalar_text(dt)], schema.get("physics.dt"))
    generator = generator_base(args, spec, where, fixed, params)
    rover = fixed.pop("rover", None)
    seeds_value = args.seeds if args.seeds is not None else spec.get("seeds", [1])
    seeds = parse_seeds(seeds_value, "--seeds" if args.seeds is not None else where)
    telemetry = args.telemetry or bool(spec.get("telemetry", False))
    timeout = args.timeout if args.timeout is not None else spec.get("timeout", 600)
    try:
        timeout = float(timeout)
    except (TypeError, ValueError):
        raise SpecError("timeout must be a number of seconds, got %r" % (timeout,)) from None
    if not timeout > 0:
        raise SpecError("timeout must be positive, got %s" % timeout)
    return {
        "world": None if world is None else str(world),
        "duration": None if duration is None else scalar_text(duration),
        "dt": None if dt is None else scalar_text(dt),
        "seeds": seeds,
        "params": params,
        "fixed": fixed,
        "telemetry": telemetry,
        "timeout": timeout,
        "generator": generator,
        "rover": rover,
    }


def is_generator_key(key):
    return key.startswith(GEN_PREFIX)


def generator_base(args, spec, where, fixed, params):
    """The generated rovers' base parameter set, or None without generator keys: {"source": the preset
    name or the absolute path of the parameter file, "sha1": of that file's bytes (an edited preset is
    generated again), "fixed": the fixed generator keys, moved out of `fixed`}."""
    preset = args.rover_preset if args.rover_preset is not None else spec.get("rover_preset")
    params_file = args.rover_params if args.rover_params is not None else spec.get("rover_params")
    gen_fixed = {k: fixed.pop(k) for k in [k for k in fixed if is_generator_key(k)]}
    uses_keys = bool(gen_fixed) or any(is_generator_key(k) for k in params)
    if preset is not None and params_file is not None:
        raise SpecError("give either --rover-preset or --rover-params, not both")
    if preset is None and params_file is None:
        if uses_keys:
            key = next(k for k in list(gen_fixed) + list(params) if is_generator_key(k))
            raise SpecError("generator key '%s' needs the rover it changes: --rover-preset NAME or --rover-params "
                            "FILE (or the spec's rover_preset / rover_params)" % key)
        return None
    if "rover" in params or "rover" in fixed:
        raise SpecError("'rover' and a generated rover (--rover-preset / --rover-params) exclude each other")
    if preset is not None:
        preset_dir = os.path.join(repo_root(), "presets")
        path = os.path.join(preset_dir, "%s.json" % preset)
        if not re.fullmatch(r"[A-Za-z0-9_.-]+", str(preset)) or not os.path.isfile(path):
            known = sorted(f[:-5] for f in os.listdir(preset_dir) if f.endswith(".json"))
            raise SpecError("rover preset '%s' not found (presets: %s)" % (preset, ", ".join(known)))
        source = str(preset)
    else:
        path = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(args.spec)), params_file)
                               if args.rover_params is None and args.spec else params_file)
        source = path
    try:
        with open(path, "rb") as f:
            digest = hashlib.sha1(f.read()).hexdigest()
    except OSError as e:
        raise SpecError("%s: cannot read the rover parameters (%s)" % (path, e.strerror)) from None
    return {"source": source, "sha1": digest, "fixed": gen_fixed}


def resolve_world(world, base_dir):
    """The absolute path of a world, looked up as rover_sim does: as given (relative to base_dir), then in
    base_dir/worlds/, then in this repository's worlds/. Runs then work from any directory (cluster nodes)."""
    repo_worlds = os.path.join(repo_root(), "worlds")
    candidates = [world] if os.path.isabs(world) else [
        os.path.join(base_dir, world), os.path.join(base_dir, "worlds", world), os.path.join(repo_worlds, world)]
    for candidate in candidates:
        if os.path.isfile(candidate):
            return os.path.abspath(candidate)
    raise SpecError("world '%s' not found (looked in %s)" % (world, ", ".join(candidates)))


def expand_runs(grid, rover_sim, out_dir, base_dir):
    """Every run of the grid (parameters in order, then seeds), each with its id and argv."""
    keys = list(grid["params"])
    runs = []
    for combo in itertools.product(*(grid["params"][k] for k in keys)):
        point = dict(zip(keys, combo))
        for seed in grid["seeds"]:
            world = resolve_world(point.get("world", grid["world"]), base_dir)
            duration = point.get("duration", grid["duration"])
            dt = point.get("dt", grid["dt"])
            sets = list(grid["fixed"].items()) + [(k, v) for k, v in point.items()
                                                  if k not in OPTION_KEYS and not is_generator_key(k)]
            identity = {"world": world, "duration": duration, "dt": dt, "seed": seed, "set": sets,
                        "telemetry": grid["telemetry"]}
            rover = point.get("rover", grid["rover"])
            generated = generated_rover(grid["generator"], point)
            if generated is not None:
                rover = os.path.join(out_dir, ROVERS_DIR, generated["hash"], ROVER_URDF)
            elif rover is not None:
                rover = resolve_rover(rover, base_dir)
            if rover is not None:  # runs without a rover option keep the ids they had before it existed
                identity["rover"] = generated["hash"] if generated else rover
            identity = json.dumps(identity, sort_keys=True)
            digest = hashlib.sha1(identity.encode("utf-8")).hexdigest()[:8]
            label = "_".join("%s=%s" % (slug(k), slug(os.path.splitext(os.path.basename(v))[0]
                                                      if k in ("world", "rover") else v))
                             for k, v in point.items())
            run_id = "%s%sseed=%d_%s" % (label[:100], "_" if label else "", seed, digest)
            run_dir = os.path.join(out_dir, "runs", run_id)
            argv = [rover_sim, "--world", world, "--seed", str(seed), "--quiet",
                    "--summary", os.path.join(run_dir, SUMMARY_FILE + ".part")]
            if duration is not None:
                argv += ["--duration", duration]
            if dt is not None:
                argv += ["--dt", dt]
            if rover is not None:
                argv += ["--rover", rover]
            if grid["telemetry"]:
                argv += ["--telemetry", os.path.join(run_dir, TELEMETRY_FILE)]
            for k, v in sets:
                argv += ["--set", "%s=%s" % (k, v)]
            run = {"id": run_id, "params": point, "seed": seed, "world": world, "duration": duration, "argv": argv}
            if rover is not None:
                run["rover"] = rover
            if generated is not None:
                run["generate"] = generated
            runs.append(run)
    return runs


def resolve_rover(rover, base_dir):
    """A --rover value as rover_sim takes it: a preset name as it is, a URDF path made absolute (runs work
    from any directory)."""
    if os.sep in rover or rover.endswith(".urdf"):
        path = rover if os.path.isabs(rover) else os.path.join(base_dir, rover)
        if not os.path.isfile(path):
            raise SpecError("rover '%s' not found (%s)" % (rover, path))
        return os.path.abspath(path)
    return rover


def generated_rover(generator, point):
    """The rover a grid point generates, or None: {"hash", "source", "set": generate_rover.py --set
    assignments (the fixed keys, then the point's)}. The hash names OUT/rovers/<hash>/: the same
    parameter set is one rover, whatever the seed or the other keys."""
    if generator is None:
        return None
    pairs = list(generator["fixed"].items()) + [(k, v) for k, v in point.items() if is_generator_key(k)]
    assignments = ["%s=%s" % (k[len(GEN_PREFIX):], v) for k, v in pairs]
    identity = json.dumps({"source": generator["source"], "sha1": generator["sha1"], "set": assignments})
    digest = hashlib.sha1(identity.encode("utf-8")).hexdigest()[:10]
    return {"hash": digest, "source": generator["source"], "set": assignments}


def rover_sim_parameters(rover_sim):
    """The --set parameters rover_sim knows, as {key: schema row}: the rows of `rover_sim --set help
    --json` (docs/simulator.md, "Command line"), each with type, min, max (and count for a list). A
    rover_sim without --json prints its text listing instead; then the keys come from that text and
    their rows are None (values are left for rover_sim to check)."""
    try:
        proc = subprocess.run([rover_sim, "--set", "help", "--json"], capture_output=True, text=True, timeout=30)
    except OSError as e:
        raise SpecError("cannot run rover_sim '%s' (%s)" % (rover_sim, e.strerror)) from None
    except subprocess.TimeoutExpired:
        raise SpecError("rover_sim '%s' --set help did not answer in 30 s" % rover_sim) from None
    try:
        rows = json.loads(proc.stdout)["parameters"]
        schema = {row["key"]: row for row in rows}
    except (ValueError, KeyError, TypeError):
        schema = {}
        for line in (proc.stdout + proc.stderr).splitlines():
            m = re.match(r"\s+([A-Za-z_][A-Za-z0-9_.]*)\s{2,}\S", line)
            if m:
                schema[m.group(1)] = None
    if not schema:
        raise SpecError("rover_sim '%s' --set help listed no keys (exit %d)" % (rover_sim, proc.returncode))
    return schema


# A number as rover_sim reads one (a whole decimal text; no hex, inf or nan).
NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")


def value_problem(text, row):
    """Why rover_sim would refuse `text` for the parameter of schema `row`, or None when it takes it:
    a number (integer, boolean: 0 or 1) within [min, max]; a list: `count` such numbers, comma-separated."""
    kind = row.get("type", "number")
    parts = text.split(",") if kind == "list" else [text]
    if kind == "list" and len(parts) != row.get("count", len(parts)):
        return "expected %d comma-separated numbers, got %d" % (row["count"], len(parts))
    for part in parts:
        v = float(part) if NUMBER.fullmatch(part) else math.nan
        if not math.isfinite(v):
            return "'%s' is not a number" % part
        if kind in ("integer", "boolean") and v != math.floor(v):
            return "'%s' is not %s" % (part, "0 or 1" if kind == "boolean" else "an integer")
        lo, hi = row.get("min"), row.get("max")
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            return "%s is out of range [%s, %s]" % (part, format_number(lo), format_number(hi))
    return None


def check_values(key, values, row):
    """SpecError for the first value of grid key `key` that rover_sim would refuse (rows: value_problem)."""
    if row is None:
        return
    for text in values:
        problem = value_problem(text, row)
        if problem:
            about = ", ".join(str(x) for x in (row.get("type", "number"), row.get("unit"), row.get("help")) if x)
            raise SpecError("%s=%s: %s (%s: %s; rover_sim --set help lists every key)"
                            % (key, text, problem, row.get("key", key), about))


def build_candidates(repo):
    """The rover_sim executables of the builds inside the repository: build/<any>/ (scripts/demo.sh
    makes build/release, scripts/test.sh build/test, .ci/run build/ci), build/ itself, build-release/ and
    out/build/. One entry per executable, symlinks resolved."""
    tail = os.path.join("apps", "rover_sim", "rover_sim")
    paths = [os.path.join(repo, d, tail) for d in ("build", "build-release", os.path.join("out", "build"))]
    paths += sorted(glob.glob(os.path.join(glob.escape(repo), "build", "*", tail)))
    found, seen = [], set()
    for p in paths:
        real = os.path.realpath(p)
        if real not in seen and os.path.isfile(p) and os.access(p, os.X_OK):
            seen.add(real)
            found.append(p)
    return found


def find_rover_sim(explicit, quiet=False):
    """--rover-sim, else $ROVER_SIM, else the most recently built rover_sim of the repository's builds
    (build_candidates), else rover_sim on PATH. Says on stderr which one it chose unless it was given."""
    given = explicit or os.environ.get("ROVER_SIM")
    if given:
        if not (os.path.isfile(given) and os.access(given, os.X_OK)):
            raise SpecError("rover_sim '%s' (%s) is not an executable file"
                            % (given, "--rover-sim" if explicit else "ROVER_SIM"))
        if not explicit and not quiet:
            sys.stderr.write("sweep: rover_sim: %s (from ROVER_SIM)\n" % given)
        return os.path.abspath(given)
    repo = repo_root()
    builds = build_candidates(repo)
    if builds:
        chosen = max(builds, key=lambda p: os.stat(p).st_mtime)
        how = "the only build found" if len(builds) == 1 else "newest of %d builds" % len(builds)
    else:
        chosen = shutil.which("rover_sim")
        how = "on PATH, no build in the repository"
    if chosen is None:
        raise SpecError("cannot find rover_sim: no build under build/ (./scripts/demo.sh or ./scripts/test.sh "
                        "make one) and none on PATH; give --rover-sim PATH or set ROVER_SIM")
    if not quiet:
        here = os.path.realpath(os.getcwd()) == os.path.realpath(repo)  # relative only from the repository root
        shown = os.path.relpath(chosen, repo) if here and chosen.startswith(repo + os.sep) else chosen
        sys.stderr.write("sweep: rover_sim: %s (%s; set ROVER_SIM to choose)\n" % (shown, how))
    return os.path.abspath(chosen)


# ----------------------------------------------------------------------------------------------- runs


def write_json_atomic(path, data):
    tmp = path + ".tmp%d" % os.getpid()
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1, sort_keys=True)
        f.write("\n")
    os.replace(tmp, path)


def read_summary(path):
    """The summary dict, or (None, reason)."""
    try:
        with open(path) as f:
            summary = json.load(f)
    except FileNotFoundError:
        return None, "no summary written"
    except (OSError, ValueError) as e:
        return None, "invalid summary JSON (%s)" % e
    if not isinstance(summary, dict) or "outcome" not in summary:
        return None, "invalid summary (no outcome)"
    return summary, ""


def fingerprint(path):
    """Which rover_sim build made a run: its path, size and modification time."""
    try:
        st = os.stat(path)
    except OSError:
        return {"path": path}
    return {"path": path, "size": st.st_size, "mtime": int(st.st_mtime)}


def made_by_other_build(out_dir, run):
    """True when the run's result records a rover_sim build other than the one its argv names now."""
    try:
        with open(os.path.join(out_dir, "runs", run["id"], RESULT_FILE)) as f:
            recorded = json.load(f).get("rover_sim")
    except (OSError, ValueError):
        return False
    return recorded is not None and recorded != fingerprint(run["argv"][0])


def was_interrupted(summary):
    """True when rover_sim ended the run early on a signal (its summary says "interrupted": true)."""
    return summary is not None and summary.get("interrupted") is True


def is_done(out_dir, run):
    """A run resume skips: its summary exists and the run was not interrupted."""
    summary, _ = read_summary(os.path.join(out_dir, "runs", run["id"], SUMMARY_FILE))
    return summary is not None and not was_interrupted(summary)


class StopRequest:
    """The signal that stops the sweep (SIGTERM, SIGINT or SIGHUP). The handler only records it; the
    threads waiting for the rover_sim children read it, pass SIGTERM to their child's process group and,
    after STOP_GRACE_S or at a second signal, SIGKILL."""

    SIGNALS = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP)

    def __init__(self):
        self.signum = 0
        self.count = 0

    def install(self):
        for s in self.SIGNALS:
            signal.signal(s, self.handler)

    def handler(self, signum, frame):
        self.signum = self.signum or signum
        self.count += 1

    def name(self):
        return signal.Signals(self.signum).name

    def exit_status(self):
        return 128 + self.signum


STOP = StopRequest()
STOP_GRACE_S = 10.0  # how long a child may take to write its outputs after SIGTERM
POLL_S = 0.2


def kill_group(proc, sig):
    try:
        os.killpg(proc.pid, sig)
    except ProcessLookupError:
        pass


def wait_child(proc, timeout):
    """Waits for a rover_sim child (the leader of its own process group). Returns (status, error):
    ok; timeout after `timeout` s (the group is killed); interrupted when the sweep is stopped (the group
    gets SIGTERM, so rover_sim writes its outputs and exits, then SIGKILL after STOP_GRACE_S or when a
    second signal arrives)."""
    deadline = time.monotonic() + timeout
    status, error, term_at = "ok", "", None
    while True:
        try:
            proc.wait(timeout=POLL_S)
            return status, error
        except subprocess.TimeoutExpired:
            pass
        now = time.monotonic()
        if term_at is not None:
            if STOP.count > 1 or now - term_at > STOP_GRACE_S:
                kill_group(proc, signal.SIGKILL)
        elif STOP.signum and status == "ok":
            kill_group(proc, signal.SIGTERM)
            term_at = now
            status, error = "interrupted", "the sweep was stopped by %s" % STOP.name()
        elif now > deadline and status == "ok":
            kill_group(proc, signal.SIGKILL)
            status, error = "timeout", "killed after the %g s timeout" % timeout


def execute_run(out_dir, run, timeout):
    """Runs one rover_sim process in its own process group (so that a timeout or a stop reaches whatever
    it started); writes runs/<id>/{summary.json, stderr.txt, result.json} and returns the result, or None
    when the sweep was stopped before the run started. The summary is written to summary.json.part and
    renamed once the process has exited, so a summary that exists is always complete; one that says
    "interrupted": true is kept, but the run counts as failed and resume runs it again."""
    if STOP.signum:
        return None
    run_dir = os.path.join(out_dir, "runs", run["id"])
    os.makedirs(run_dir, exist_ok=True)
    part = os.path.join(run_dir, SUMMARY_FILE + ".part")
    final = os.path.join(run_dir, SUMMARY_FILE)
    for stale in (part, final):
        if os.path.exists(stale):
            os.remove(stale)
    log_path = os.path.join(run_dir, STDERR_FILE)
    start = time.monotonic()
    exit_code = None
    generate_error = ensure_rover(out_dir, run["generate"]) if "generate" in run else None
    with open(log_path, "wb") as log:
        proc = None
        if generate_error is not None:
            exit_code, message = generate_error
            status, error = "failed", "the rover was not generated (generate_rover.py exit %s): %s" % (exit_code,
                                                                                                      message)
            log.write(message.encode("utf-8"))
        else:
            try:
                proc = subprocess.Popen(run["argv"], stdout=log, stderr=subprocess.STDOUT,
                                        stdin=subprocess.DEVNULL, start_new_session=True)
            except OSError as e:
                status, error = "failed", "cannot start rover_sim: %s" % e.strerror
                log.write(error.encode("utf-8"))
    if proc is not None:
        status, error = wait_child(proc, timeout)
        exit_code = proc.returncode
    wall = time.monotonic() - start
    if status == "ok" and exit_code != 0 and generate_error is None:
        status = "failed"
        error = "exit status %d" % exit_code if exit_code > 0 else "killed by signal %d" % -exit_code
    summary, reason = read_summary(part)
    if summary is not None:
        os.replace(part, final)
        if status in ("ok", "failed") and was_interrupted(summary):  # rover_sim exits 128+N when interrupted
            status, error = "interrupted", INTERRUPTED_ERROR
    elif status == "ok":
        status, error = "failed", reason
    with open(log_path, "rb") as f:
        output = f.read().decode("utf-8", "replace")
    result = {"id": run["id"], "status": status, "exit_code": exit_code, "error": error,
              "run_wall_s": round(wall, 3), "stderr_tail": tail(output), "argv": run["argv"],
              "rover_sim": fingerprint(run["argv"][0])}
    write_json_atomic(os.path.join(run_dir, RESULT_FILE), result)
    return result


GENERATE_LOCK = threading.Lock()
GENERATE_FAILED = {}  # hash -> (exit status, message): each bad parameter set is tried once per sweep
GENERATE_TIMEOUT_S = 300


def ensure_rover(out_dir, generate):
    """Generates the rover `generate` (generated_rover) into OUT/rovers/<hash>/ unless it is there:
    urdf/rover.urdf, meshes/ and params.json (the generator's source and --set assignments). Written into
    a folder of its own and renamed into place, so that a rover folder is always complete, also when
    several cluster jobs generate the same one. Returns None, or (exit status, message) when the
    generator refused the parameters (exit 2 and its one-line message naming the parameter)."""
    final = os.path.join(out_dir, ROVERS_DIR, generate["hash"])
    with GENERATE_LOCK:
        if os.path.isfile(os.path.join(final, ROVER_URDF)):
            return None
        if generate["hash"] in GENERATE_FAILED:
            return GENERATE_FAILED[generate["hash"]]
        work = "%s.part%d" % (final, os.getpid())
        shutil.rmtree(work, ignore_errors=True)
        cmd = [sys.executable, GENERATOR, generate["source"], "--out", work, "--quiet"]
        for assignment in generate["set"]:
            cmd += ["--set", assignment]
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=GENERATE_TIMEOUT_S)
            code, message = proc.returncode, (proc.stderr.strip() or proc.stdout.strip()).splitlines()
            message = " | ".join(message) if message else "no message"
        except subprocess.TimeoutExpired:
            code, message = None, "generate_rover.py did not finish in %d s" % GENERATE_TIMEOUT_S
        urdfs = sorted(glob.glob(os.path.join(glob.escape(work), "urdf", "*.urdf")))
        if code == 0 and len(urdfs) != 1:
            code, message = 1, "generate_rover.py wrote %d URDF files, expected 1" % len(urdfs)
        if code != 0:
            shutil.rmtree(work, ignore_errors=True)
            GENERATE_FAILED[generate["hash"]] = (code, message)
            return code, message
        # the meshes are referenced relative to urdf/, so the file can take the name every rover has
        os.replace(urdfs[0], os.path.join(work, ROVER_URDF))
        write_json_atomic(os.path.join(work, ROVER_PARAMS_FILE), {"source": generate["source"],
                                                                   "set": generate["set"]})
        if os.path.isdir(final) and not os.path.isfile(os.path.join(final, ROVER_URDF)):
            shutil.rmtree(final, ignore_errors=True)  # not a rover this tool wrote
        try:
            os.rename(work, final)
        except OSError as e:
            shutil.rmtree(work, ignore_errors=True)
            if not os.path.isfile(os.path.join(final, ROVER_URDF)):  # else another job made it first
                return 1, "cannot move the generated rover to %s (%s)" % (final, e.strerror)
        return None


def tail(text):
    text = text.strip()
    if len(text) > STDERR_TAIL_CHARS:
        text = "..." + text[-STDERR_TAIL_CHARS:]
    return " | ".join(line.strip() for line in text.splitlines() if line.strip())


class Progress:
    """One status line on stderr: done/total, failures, elapsed, ETA (rewritten in place on a terminal,
    otherwise printed every 10 % or 10 s)."""

    def __init__(self, total, skipped, quiet):
        self.total, self.done, self.failed, self.skipped = total, skipped, 0, skipped
        self.start = time.monotonic()
        self.quiet = quiet
        self.tty = sys.stderr.isatty()
        self.last_print = 0.0
        self.last_decile = -1
        self.last_text = ""
        self.lock = threading.Lock()

    def update(self, ok):
        with self.lock:
            self.done += 1
            if not ok:
                self.failed += 1
            self.show()

    def line(self):
        elapsed = time.monotonic() - self.start
        ran = self.done - self.skipped
        remaining = self.total - self.done
        eta = "--:--" if ran == 0 else clock(elapsed / ran * remaining)
        return "sweep: %d/%d runs done, %d failed, elapsed %s, ETA %s" % (
            self.done, self.total, self.failed, clock(elapsed), eta)

    def show(self, final=False):
        if self.quiet:
            return
        now = time.monotonic()
        if self.tty:
            sys.stderr.write("\r" + self.line() + ("\n" if final else "\033[K"))
        else:
            decile = self.done * 10 // max(1, self.total)
            text = self.line()
            if text != self.last_text and (final or decile != self.last_decile or now - self.last_print > 10):
                sys.stderr.write(text + "\n")
                self.last_decile, self.last_print, self.last_text = decile, now, text
        sys.stderr.flush()


def clock(seconds):
    seconds = int(round(seconds))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return "%d:%02d:%02d" % (h, m, s) if h else "%d:%02d" % (m, s)


def run_local(out_dir, runs, jobs, timeout, force, quiet):
    """Runs every run not done yet, `jobs` processes at a time; returns (ran, failed, wall seconds).
    When STOP is set, no further run starts, the running ones are stopped (wait_child) and recorded."""
    todo = [r for r in runs if force or not is_done(out_dir, r)]
    progress = Progress(len(runs), len(runs) - len(todo), quiet)
    if len(todo) < len(runs):
        done = [r for r in runs if r not in todo]
        stale = sum(1 for r in done if made_by_other_build(out_dir, r))
        if not quiet:
            sys.stderr.write("sweep: %d of %d runs already have a summary, skipped (--force reruns them)\n"
                             % (len(done), len(runs)))
        if stale:
            sys.stderr.write("sweep: warning: %d of the skipped runs were made by another rover_sim build "
                             "(its path, size or time differ); --force reruns them\n" % stale)
    progress.show()
    ran = failed = 0
    start = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        pending = {pool.submit(execute_run, out_dir, r, timeout) for r in todo}
        cancelled = False
        while pending:
            # a timed wait, so that a signal is seen within POLL_S
            done, pending = concurrent.futures.wait(pending, timeout=POLL_S,
                                                    return_when=concurrent.futures.FIRST_COMPLETED)
            for fut in done:
                result = None if fut.cancelled() else fut.result()
                if result is not None:
                    ok = result["status"] == "ok"
                    ran += 1
                    failed += 0 if ok else 1
                    progress.update(ok)
            if STOP.signum and not cancelled:
                cancelled = True
                for fut in pending:
                    fut.cancel()
    wall = time.monotonic() - start
    progress.show(final=True)
    return ran, failed, wall


# ------------------------------------------------------------------------------------------ aggregate


def aggregate(out_dir, manifest, csv_path):
    """Writes one CSV row per run of the manifest (done, failed or never run); returns the rows."""
    param_keys = list(manifest["params"])
    generator = manifest.get("generator") or {}
    gen_fixed = generator.get("fixed", {})
    rover_column = any("rover" in run for run in manifest["runs"])
    rows, summary_keys = [], []
    for run in manifest["runs"]:
        run_dir = os.path.join(out_dir, "runs", run["id"])
        row = {"run_id": run["id"], "world": run["world"], "duration": run["duration"] or "", "seed": run["seed"]}
        if "generate" in run:  # the generated URDF, relative to OUT
            row["rover"] = os.path.join(ROVERS_DIR, run["generate"]["hash"], ROVER_URDF)
        elif "rover" in run:
            row["rover"] = run["rover"]
        row.update(gen_fixed)
        for k in param_keys:
            if k not in ("world", "rover"):
                row[k] = run["params"].get(k, "")
        try:
            with open(os.path.join(run_dir, RESULT_FILE)) as f:
                result = json.load(f)
        except (OSError, ValueError):
            result = None
        summary, reason = read_summary(os.path.join(run_dir, SUMMARY_FILE))
        if result is None:
            row.update(status="ok" if summary else "missing", exit_code="",
                       error="" if summary else "not run yet (no result in %s)" % run_dir)
        else:
            row.update(status=result["status"], exit_code="" if result["exit_code"] is None else result["exit_code"],
                       error=result["error"], run_wall_s=result["run_wall_s"], stderr_tail=result["stderr_tail"])
        if summary is not None:
            row["outcome"] = summary.get("outcome", "")
            row["world_name"] = summary.get("world", "")
            for k, v in flatten_summary(summary).items():
                if k == "seed":
                    continue
                if k not in summary_keys:
                    summary_keys.append(k)
                row[k] = v
        else:
            row["outcome"] = ""
            if row["status"] == "ok":
                row.update(status="failed", error=reason)
        if row["status"] == "ok" and was_interrupted(summary):
            row.update(status="interrupted", error=INTERRUPTED_ERROR)
        rows.append(row)
    fixed_front = ["run_id", "status", "exit_code", "outcome", "world", "world_name", "duration", "seed"]
    columns = fixed_front + (["rover"] if rover_column else []) + list(gen_fixed)
    columns += [k for k in param_keys if k not in ("world", "rover")]
    columns += [k for k in summary_keys if k not in columns]
    columns += ["run_wall_s", "error", "stderr_tail"]
    os.makedirs(os.path.dirname(os.path.abspath(csv_path)), exist_ok=True)
    tmp = csv_path + ".tmp"
    with open(tmp, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow({c: row.get(c, "") for c in columns})
    os.replace(tmp, csv_path)
    return rows


# --------------------------------------------------------------------------------------- cluster files


def run_one_command(out_dir, run_id):
    """The shell command that runs one run through this script (used by the job list and Slurm)."""
    return " ".join(shlex.quote(a) for a in
                    ["python3", os.path.abspath(__file__), "--out", os.path.abspath(out_dir),
                     "--run-one", run_id])


def emit_parallel(path, out_dir, runs):
    """A GNU parallel job list: one shell command per line (`parallel -j N < FILE`)."""
    with open(path, "w") as f:
        for run in runs:
            f.write(run_one_command(out_dir, run["id"]) + "\n")


def emit_slurm(path, out_dir, runs, timeout, per_task, throttle):
    """A Slurm job-array script: task i runs lines i*per_task+1 .. (i+1)*per_task of the embedded job list."""
    tasks = (len(runs) + per_task - 1) // per_task
    minutes = max(1, int(math.ceil(timeout * per_task / 60.0)) + 1)
    log_dir = os.path.join(os.path.abspath(out_dir), "slurm")
    os.makedirs(log_dir, exist_ok=True)
    array = "0-%d" % (tasks - 1) + ("%%%d" % throttle if throttle else "")
    lines = [
        "#!/bin/bash",
        "# Slurm job array written by scripts/sweep.py: %d runs, %d per array task." % (len(runs), per_task),
        "# Submit with: sbatch %s ; then: %s --out %s --aggregate" % (
            shlex.quote(os.path.abspath(path)), shlex.quote(os.path.abspath(__file__)),
            shlex.quote(os.path.abspath(out_dir))),
        "#SBATCH --job-name=rover_sweep",
        "#SBATCH --array=%s" % array,
        "#SBATCH --ntasks=1",
        "#SBATCH --cpus-per-task=1",
        "#SBATCH --time=%d:%02d:00" % divmod(minutes, 60),
        "#SBATCH --output=%s/%%A_%%a.out" % log_dir,
        "set -u",
        ': "${SLURM_ARRAY_TASK_ID:?this script is meant for sbatch (a job array)}"',
        "per_task=%d" % per_task,
        "first=$(( SLURM_ARRAY_TASK_ID * per_task + 1 ))",
        "last=$(( first + per_task - 1 ))",
        "status=0",
        "while IFS= read -r cmd; do",
        '  bash -c "$cmd" || status=1',
        "done < <(sed -n \"${first},${last}p\" <<'SWEEP_JOBS'",
    ]
    lines += [run_one_command(out_dir, run["id"]) for run in runs]
    lines += ["SWEEP_JOBS", ")", "exit $status"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.chmod(path, 0o755)


# ------------------------------------------------------------------------------------------------ main


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="sweep.py", description=__doc__.split("\n\n")[0] + "\n\n" + __doc__.split("\n\n", 1)[1],
        epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    g = p.add_argument_group("grid")
    g.add_argument("--spec", metavar="FILE", help="grid spec, JSON (.json) or TOML; the options below override it")
    g.add_argument("--param", action="append", default=[], metavar="KEY=V1,V2,...",
                   help="a grid axis given by its values")
    g.add_argument("--range", action="append", default=[], metavar="KEY=START:STOP:STEP",
                   help="a grid axis given by a range")
    g.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a fixed rover_sim --set for every run")
    g.add_argument("--seeds", metavar="LIST|A:B", help="seeds, e.g. 1,2,3 or 1:10 (default 1)")
    g.add_argument("--world", metavar="PATH|NAME", help="world file (or vary 'world' with --param)")
    g.add_argument("--rover-preset", metavar="NAME",
                   help="generate the rovers from this preset of presets/ (with the grid's gen.KEY values)")
    g.add_argument("--rover-params", metavar="FILE",
                   help="generate the rovers from this parameter file (with the grid's gen.KEY values)")
    g.add_argument("--duration", metavar="S", help="simulated seconds of every run (default: the world's)")
    g.add_argument("--telemetry", action="store_true", help="write a telemetry CSV per run")
    g.add_argument("--timeout", type=float, metavar="S", help="wall-clock limit per run (default 600 s)")
    r = p.add_argument_group("running")
    r.add_argument("--out", metavar="DIR", help="output directory (runs/, sweep.json, results.csv)")
    r.add_argument("--rover-sim", metavar="PATH", help="the rover_sim executable (default $ROVER_SIM or a build)")
    r.add_argument("--jobs", "-j", type=int, default=os.cpu_count() or 1,
                   help="parallel runs (default: all cores, %(default)s)")
    r.add_argument("--force", action="store_true", help="rerun runs that already have a summary")
    r.add_argument("--csv", metavar="FILE", help="aggregated CSV (default OUT/results.csv)")
    r.add_argument("--quiet", "-q", action="store_true", help="no progress line")
    r.add_argument("--dry-run", action="store_true", help="print the rover_sim commands and stop")
    c = p.add_argument_group("cluster and aggregation (these do not run the sweep locally)")
    c.add_argument("--emit-parallel", metavar="FILE", help="write a GNU parallel job list (one command per run)")
    c.add_argument("--emit-slurm", metavar="FILE", help="write a Slurm job-array script")
    c.add_argument("--slurm-per-task", type=int, default=1, metavar="K", help="runs per Slurm array task (default 1)")
    c.add_argument("--slurm-throttle", type=int, default=0, metavar="N", help="at most N array tasks at once (%%N)")
    c.add_argument("--aggregate", action="store_true", help="only combine the summaries in OUT into the CSV")
    c.add_argument("--run-one", metavar="RUN_ID", help=argparse.SUPPRESS)
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        return run_main(args)
    except SpecError as e:
        sys.stderr.write("sweep.py: error: %s\n" % e)
        return 2


def load_manifest(out_dir):
    path = os.path.join(out_dir, MANIFEST)
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        raise SpecError("%s: no sweep manifest here (run the sweep or --emit-* first)" % path) from None
    except (OSError, ValueError) as e:
        raise SpecError("%s: cannot read the manifest (%s)" % (path, e)) from None


def run_main(args):
    if not args.out:
        raise SpecError("--out DIR is required")
    out_dir = os.path.abspath(args.out)
    csv_path = os.path.abspath(args.csv) if args.csv else os.path.join(out_dir, "results.csv")
    grid_given = bool(args.spec or args.param or args.range or args.set or args.world or args.seeds
                      or args.duration or args.telemetry or args.rover_preset or args.rover_params)

    if args.run_one:
        manifest = load_manifest(out_dir)
        run = next((r for r in manifest["runs"] if r["id"] == args.run_one), None)
        if run is None:
            raise SpecError("run '%s' is not in %s" % (args.run_one, os.path.join(out_dir, MANIFEST)))
        if not args.force and is_done(out_dir, run):
            return 0
        STOP.install()
        result = execute_run(out_dir, run, manifest["timeout"])
        if result is not None and result["status"] != "ok":
            sys.stderr.write("sweep.py: run %s %s: %s %s\n" % (run["id"], result["status"], result["error"],
                                                               result["stderr_tail"]))
        if STOP.signum:
            return STOP.exit_status()
        return 0 if result["status"] == "ok" else 1

    if args.aggregate and not grid_given:
        manifest = load_manifest(out_dir)
        rows = aggregate(out_dir, manifest, csv_path)
        bad = sum(1 for r in rows if r["status"] != "ok")
        print("sweep: %d rows (%d not ok) -> %s" % (len(rows), bad, csv_path))
        return 0 if bad == 0 else 1

    if args.jobs < 1:
        raise SpecError("--jobs must be at least 1")
    if args.slurm_per_task < 1 or args.slurm_throttle < 0:
        raise SpecError("--slurm-per-task must be >= 1 and --slurm-throttle >= 0")
    rover_sim = find_rover_sim(args.rover_sim, args.quiet)
    grid = build_grid(args, rover_sim_parameters(rover_sim))
    runs = expand_runs(grid, rover_sim, out_dir, os.getcwd())
    if args.dry_run:
        for run in runs:
            print(" ".join(shlex.quote(a) for a in run["argv"]))
        return 0
    os.makedirs(os.path.join(out_dir, "runs"), exist_ok=True)
    manifest = {"rover_sim": rover_sim, "params": grid["params"], "fixed": grid["fixed"], "seeds": grid["seeds"],
                "timeout": grid["timeout"], "generator": grid["generator"], "runs": runs}
    write_json_atomic(os.path.join(out_dir, MANIFEST), manifest)

    if args.emit_parallel or args.emit_slurm:
        if args.emit_parallel:
            emit_parallel(args.emit_parallel, out_dir, runs)
            print("sweep: %d jobs -> %s (run: parallel -j N < %s)"
                  % (len(runs), args.emit_parallel, args.emit_parallel))
        if args.emit_slurm:
            emit_slurm(args.emit_slurm, out_dir, runs, grid["timeout"], args.slurm_per_task, args.slurm_throttle)
            print("sweep: Slurm array of %d tasks -> %s (run: sbatch %s)" % (
                (len(runs) + args.slurm_per_task - 1) // args.slurm_per_task, args.emit_slurm, args.emit_slurm))
        print("sweep: afterwards: %s --out %s --aggregate" % (os.path.relpath(os.path.abspath(__file__)), args.out))
        return 0

    STOP.install()
    ran, failed, wall = run_local(out_dir, runs, args.jobs, grid["timeout"], args.force, args.quiet)
    rows = aggregate(out_dir, manifest, csv_path)
    bad = sum(1 for r in rows if r["status"] != "ok")
    rate = "" if ran == 0 or wall <= 0 else ", %.1f runs/min with --jobs %d" % (ran / wall * 60.0, args.jobs)
    print("sweep: %d runs (%d ran now in %.1f s%s), %d not ok -> %s" % (len(rows), ran, wall, rate, bad, csv_path))
    if STOP.signum:
        sys.stderr.write("sweep.py: stopped by %s: the runs it stopped are rows with status interrupted; "
                         "rerun the same command to resume\n" % STOP.name())
        return STOP.exit_status()
    return 0 if bad == 0 else 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:
        sys.stderr.write("\nsweep.py: interrupted; rerun the same command to resume\n")
        sys.exit(130)
