"""Shared helpers of the experiment scripts: find rover_sim, run scripts/sweep.py, derive world files,
read results and telemetry, and load matplotlib.

The plots need matplotlib (with numpy); nothing is installed from here. Install them with
scripts/install_deps.sh --with-plots (Debian packages) or pip install -r scripts/requirements.txt."""

import argparse
import csv
import functools
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SWEEP = os.path.join(REPO, "scripts", "sweep.py")
IMG_DIR = os.path.join(REPO, "docs", "img")
PLOT_DEPS_HINT = ("install them with scripts/install_deps.sh --with-plots (Debian: python3-matplotlib, "
                  "python3-numpy) or pip install -r scripts/requirements.txt")

sys.path.insert(0, os.path.dirname(SWEEP))
import sweep  # noqa: E402  (the rover_sim look-up)


@functools.lru_cache(maxsize=None)
def rover_sim():
    """The rover_sim sweep.py would choose: $ROVER_SIM, else the newest build of this repository."""
    try:
        return sweep.find_rover_sim(None)
    except sweep.SpecError as e:
        sys.exit("experiments: %s" % e)


def out_dir(name):
    """out/experiments/<name> (or $EXPERIMENT_OUT/<name>)."""
    base = os.environ.get("EXPERIMENT_OUT", os.path.join(REPO, "out", "experiments"))
    path = os.path.join(base, name)
    os.makedirs(path, exist_ok=True)
    return path


def run_sweep(out, args, jobs=None, allow_failures=False):
    """Runs sweep.py with `args` into `out`; returns the rows of its CSV. Exits on a bad spec."""
    cmd = [sys.executable, SWEEP, "--rover-sim", rover_sim(), "--out", out] + list(args)
    if jobs:
        cmd += ["--jobs", str(jobs)]
    print("+ " + " ".join(cmd[1:]), flush=True)
    rc = subprocess.call(cmd)
    if rc == 2 or (rc != 0 and not allow_failures):
        sys.exit("sweep failed with exit status %d" % rc)
    return read_csv(os.path.join(out, "results.csv"))


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_telemetry(path):
    """Telemetry CSV as a dict of column -> list of floats (empty cells become NaN)."""
    cols = {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        for name in reader.fieldnames:
            cols[name] = []
        for row in reader:
            for name in reader.fieldnames:
                v = row[name]
                cols[name].append(float(v) if v not in ("", None) else math.nan)
    return cols


def derive_world(base, path, edits=None, mission=None, extra=None, name=None):
    """Writes a copy of world file `base` to `path`. `edits` maps a top-level tag (rover, physics, stairs,
    ...) to attributes to set on its first element (created when missing); `mission`, a list of
    (tag, attributes), replaces the mission; `extra` adds top-level elements. The URDF path is made
    absolute so that the copy works from any directory."""
    tree = ET.parse(base)
    root = tree.getroot()
    base_dir = os.path.dirname(os.path.abspath(base))
    if name:
        root.set("name", name)
    r = root.find("rover")
    r.set("urdf", os.path.normpath(os.path.join(base_dir, r.get("urdf"))))
    for tag, attrs in (edits or {}).items():
        e = root.find(tag)
        if e is None:
            e = ET.SubElement(root, tag)
        for k, v in attrs.items():
            e.set(k, str(v))
    for tag, attrs in extra or []:
        ET.SubElement(root, tag, {k: str(v) for k, v in attrs.items()})
    if mission is not None:
        old = root.find("mission")
        if old is not None:
            root.remove(old)
        m = ET.SubElement(root, "mission")
        for tag, attrs in mission:
            ET.SubElement(m, tag, {k: str(v) for k, v in attrs.items()})
    ET.indent(tree)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tree.write(path, xml_declaration=True, encoding="unicode")
    return path


PAPER_WHEELBASE = 0.78  # m, a + c of the paper rover: the length the worlds' courses were made for
# --set keys a preset needs beyond the worlds' defaults: the msl rover's 899 kg sag 0.17 m into the
# default contact (docs/robot.md, "Presets")
PRESET_SETS = {"msl": {"contact.stiffness": "1e7", "contact.damping": "1e5"}}


@functools.lru_cache(maxsize=None)
def one_step_world(out):
    """climbing.py's course: worlds/stairs.world cut to one step 0.8 m ahead (a 1 m tread, a 3 m top,
    2 m wide) and a goal 2.6 m ahead, where all six wheels are on top; written to out/step.world."""
    return derive_world(
        os.path.join(REPO, "worlds", "stairs.world"), os.path.join(out, "step.world"), name="step",
        edits={"stairs": {"position": "0.8 0 0", "steps": 1, "run": 1.0, "landing": 3.0, "width": 2.0}},
        mission=[("drive_to", {"name": "top", "position": "2.6 0", "tolerance": 0.05})])


def preset(name):
    """The parameters of presets/<name>.json."""
    import json
    with open(os.path.join(REPO, "presets", name + ".json")) as f:
        return json.load(f)


def wheelbase_scale(name):
    """The preset's wheelbase (a + c) over the paper rover's."""
    layout = preset(name)["layout"]
    return (layout["a"] + layout["c"]) / PAPER_WHEELBASE


def contact_args(name, extra=None):
    """sweep.py --set arguments of PRESET_SETS[name], with `extra` keys added."""
    sets = dict(PRESET_SETS.get(name, {}), **(extra or {}))
    return [a for k, v in sets.items() for a in ("--set", "%s=%s" % (k, v))]


def slug(text):
    """A folder name from a label."""
    return "".join(c if c.isalnum() or c in ".-" else "_" for c in text)


def pyplot():
    """matplotlib.pyplot with the Agg backend; exits with one line saying how to install it when missing."""
    try:
        import matplotlib
    except ImportError:
        sys.exit("experiments: the plots need matplotlib and numpy, not installed for %s; %s"
                 % (sys.executable, PLOT_DEPS_HINT))
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({"figure.dpi": 110, "font.size": 10, "axes.grid": True, "grid.alpha": 0.3})
    return plt


def check_plotting():
    """Exits now, not after a long sweep, when matplotlib is missing."""
    pyplot()


def save(fig, name, title=None):
    """Writes docs/img/<name>; with `title`, as the figure's title above a tight layout."""
    if title:
        fig.suptitle(title)
        fig.tight_layout()
    os.makedirs(IMG_DIR, exist_ok=True)
    path = os.path.join(IMG_DIR, name)
    fig.savefig(path, bbox_inches="tight")
    print("wrote " + os.path.relpath(path, REPO))
    return path


def num(row, key):
    v = row.get(key, "")
    return float(v) if v not in ("", None) else math.nan


if __name__ == "__main__":
    check_plotting()  # scripts/experiments/run_all.sh: fails before building when the plots cannot be made


def parser(doc):
    """The command line every experiment takes: its docstring as the description, --jobs (parallel runs)."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=None, help="parallel runs (default: the sweep tool's)")
    return ap


def start(doc, name):
    """An experiment's start: its command line (parser()) parsed, plotting checked, its output folder
    out/NAME made: (args, out)."""
    args = parser(doc).parse_args()
    check_plotting()
    return args, out_dir(name)
