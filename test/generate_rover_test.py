#!/usr/bin/env python3
"""Tests of scripts/generate_rover.py: the committed URDFs and meshes are its output, the geometry and the
inertias follow from the parameters (checked by a second method), and bad parameters are one line naming the
parameter, exit status 2.

usage: test/generate_rover_test.py   (exit status 0 when every check passes)
"""
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

ROOT = pathlib.Path(__file__).resolve().parent.parent
TOOL = ROOT / "scripts" / "generate_rover.py"
PRESETS = sorted(p.stem for p in (ROOT / "presets").glob("*.json"))
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def run(*args):
    return subprocess.run([sys.executable, str(TOOL), *args], capture_output=True, text=True)


_generated = {}


def fresh(tmp, preset):
    """The URDF that the generator writes for `preset` now (once per run), in a scratch folder."""
    if preset not in _generated:
        _generated[preset] = generate(tmp / ("fresh_" + preset), preset)
    return _generated[preset]


def generate(out, source="paper", *sets):
    args = [source, "--quiet", "--out", str(out)]
    for s in sets:
        args += ["--set", s]
    proc = run(*args)
    if proc.returncode != 0:
        raise AssertionError("generate_rover %s failed: %s" % (" ".join(args), proc.stderr.strip()))
    name = "rover.urdf" if source == "paper" else pathlib.Path(source).stem + ".urdf"
    return out / "urdf" / name


# ---- a second reading of the URDF: joint chains, boxes --------------------------------------------------------
def floats(text):
    return [float(v) for v in text.split()]


def parse(path):
    root = ET.parse(path).getroot()
    links = {l.get("name"): l for l in root.findall("link")}
    joints = {j.get("name"): j for j in root.findall("joint")}
    return root, links, joints


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def position_in_base(joints, child):
    """Origin of link `child` in base_link at the zero configuration, by chaining the joint origins."""
    by_child = {j.find("child").get("link"): j for j in joints.values()}
    chain = []
    while child != "base_link":
        j = by_child[child]
        chain.append(j)
        child = j.find("parent").get("link")
    pos, rot = [0.0, 0.0, 0.0], [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    for j in reversed(chain):
        o = j.find("origin")
        xyz, rpy = floats(o.get("xyz")), floats(o.get("rpy"))
        pos = [pos[i] + sum(rot[i][k] * xyz[k] for k in range(3)) for i in range(3)]
        r = rpy_matrix(*rpy)
        rot = [[sum(rot[i][k] * r[k][c] for k in range(3)) for c in range(3)] for i in range(3)]
    return pos


def inertia_by_cells(link, n=5):
    """Mass, centre of mass and inertia of a link's collision boxes at uniform density, each box cut into n^3
    cells: a second method beside the generator's sums over whole boxes (a cell is a point mass plus its own
    small-box moment, so the result is exact, not a quadrature estimate)."""
    cells = []
    for c in link.findall("collision"):
        size = floats(c.find("geometry/box").get("size"))
        o = c.find("origin")
        centre, rot = floats(o.get("xyz")), rpy_matrix(*floats(o.get("rpy")))
        h = [s / n for s in size]
        own = [h[1] ** 2 + h[2] ** 2, h[0] ** 2 + h[2] ** 2, h[0] ** 2 + h[1] ** 2]  # x 1/12 per unit mass
        own_link = [[sum(rot[i][k] * own[k] * rot[j][k] for k in range(3)) / 12 for j in range(3)] for i in range(3)]
        w = h[0] * h[1] * h[2]
        steps = [[(i + 0.5) * hs - s / 2 for i in range(n)] for hs, s in zip(h, size)]
        for x in steps[0]:
            for y in steps[1]:
                for z in steps[2]:
                    p = [centre[i] + rot[i][0] * x + rot[i][1] * y + rot[i][2] * z for i in range(3)]
                    cells.append((w, p, own_link))
    mass = float(link.find("inertial/mass").get("value"))
    volume = sum(w for w, _, _ in cells)
    com = [sum(w * p[i] for w, p, _ in cells) / volume for i in range(3)]
    inertia = [[0.0] * 3 for _ in range(3)]
    for w, p, own in cells:
        m = mass * w / volume
        d = [p[i] - com[i] for i in range(3)]
        dd = sum(v * v for v in d)
        for i in range(3):
            for j in range(3):
                inertia[i][j] += m * ((dd if i == j else 0.0) - d[i] * d[j] + own[i][j])
    return com, inertia


def urdf_inertia(link):
    i = link.find("inertial/inertia")
    g = {k: float(i.get(k)) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
    return [[g["ixx"], g["ixy"], g["ixz"]], [g["ixy"], g["iyy"], g["iyz"]], [g["ixz"], g["iyz"], g["izz"]]]


# ---- the tests ------------------------------------------------------------------------------------------------
def test_committed_files_are_the_output(tmp):
    for preset in PRESETS:
        urdf = fresh(tmp, preset)
        committed = ROOT / "urdf" / urdf.name
        check(urdf.read_bytes() == committed.read_bytes(), "%s: committed %s is the generator's output"
              % (preset, committed.relative_to(ROOT)))
        mesh_out = urdf.parent.parent / "meshes" / ("" if preset == "paper" else preset)
        mesh_committed = ROOT / "meshes" / ("" if preset == "paper" else preset)
        names = sorted(p.name for p in mesh_out.glob("*.ply"))
        same = names == sorted(p.name for p in mesh_committed.glob("*.ply")) and all(
            (mesh_out / n).read_bytes() == (mesh_committed / n).read_bytes() for n in names)
        check(same and names, "%s: committed %d meshes are the generator's output" % (preset, len(names)))


def test_layout_follows_the_parameters(tmp):
    """Wheel centres found by chaining the joint origins sit at x = a, 0, -c, y = +-track/2, z = -pivot_height."""
    for preset in PRESETS:
        params = json.loads((ROOT / "presets" / (preset + ".json")).read_text())
        lay = params["layout"]
        _, _, joints = parse(fresh(tmp, preset))
        expected = {1: (lay["a"], 1), 2: (0.0, 1), 3: (-lay["c"], 1), 4: (-lay["c"], -1), 5: (0.0, -1),
                    6: (lay["a"], -1)}
        worst = 0.0
        for n, (x, side) in expected.items():
            p = position_in_base(joints, "wheel_%d" % n)
            worst = max(worst, abs(p[0] - x), abs(p[1] - side * lay["track"] / 2), abs(p[2] + lay["pivot_height"]))
        check(worst < 1e-9, "%s: wheel centres at a, 0, -c, +-track/2, -pivot_height (worst %.1e m)" % (preset, worst))


def test_set_moves_the_wheels(tmp):
    urdf = generate(tmp / "set", "paper", "layout.a=0.45", "layout.track=0.8", "wheel.radius=0.11")
    _, links, joints = parse(urdf)
    front = position_in_base(joints, "wheel_6")
    radius = float(links["wheel_6"].find("collision/geometry/cylinder").get("radius"))
    check(abs(front[0] - 0.45) < 1e-9 and abs(front[1] + 0.4) < 1e-9 and radius == 0.11,
          "--set layout.a=0.45 layout.track=0.8 wheel.radius=0.11: wheel 6 at (%.3f, %.3f), r %.3f"
          % (front[0], front[1], radius))
    ixx = float(links["wheel_6"].find("inertial/inertia").get("iyy"))
    check(abs(ixx - 0.5 * 1.0 * 0.11 ** 2) < 1e-12, "wheel inertia about its axle is m r^2 / 2 (%.6g)" % ixx)


def test_inertias_by_a_second_method(tmp):
    """Whole-box sums against cell sums; the URDF prints 10 significant digits, so they agree to 1e-9."""
    for preset in PRESETS:
        _, links, _ = parse(fresh(tmp, preset))
        for name in ("base_link", "rocker_left", "bogie_right", "steer_1") + (
                ("arm_link_2", "tool") if "tool" in links else ()):
            com, cells = inertia_by_cells(links[name])
            given = urdf_inertia(links[name])
            scale = max(abs(given[i][i]) for i in range(3))
            err = max(abs(given[i][j] - cells[i][j]) for i in range(3) for j in range(3)) / scale
            com_given = floats(links[name].find("inertial/origin").get("xyz"))
            com_err = max(abs(a - b) for a, b in zip(com, com_given))
            check(err < 1e-9 and com_err < 1e-9, "%s %s: inertia within %.0e of the cell sum, COM within %.0e m"
                  % (preset, name, err, com_err))


def test_description_element(tmp):
    for preset in PRESETS:
        root, links, joints = parse(fresh(tmp, preset))
        d = root.find("mobmanip_rover")
        wheels = [(w.get("number"), w.get("joint"), w.get("steer")) for w in d.findall("wheel")]
        ok = d.get("version") == "1" and wheels == [
            (str(n), "wheel_%d_joint" % n, "steer_%d_joint" % n if n in (1, 3, 4, 6) else None) for n in range(1, 7)]
        ok = ok and d.find("differential").get("joint") == "rocker_right_joint"
        ok = ok and joints["rocker_right_joint"].find("mimic").get("joint") == "rocker_left_joint"
        named = [e.get("joint") for e in d.findall("wheel")] + [e.get("steer") for e in d.findall("wheel")]
        named += [e.get("joint") for e in d.findall("rocker") + d.findall("bogie")]
        arm = d.find("arm")
        if arm is not None:
            named += [j.get("name") for j in arm.findall("joint")]
            ok = ok and arm.get("base") in links and arm.get("tool") in links
        ok = ok and all(n in joints for n in named if n)
        has_arm = "tool" in links
        ok = ok and (arm is not None) == has_arm
        check(ok, "%s: <mobmanip_rover> names every wheel, steer, rocker, bogie%s joint that the URDF has"
              % (preset, " and arm" if has_arm else " (no arm)"))


BAD = [
    ("wheel.radius=0", "wheel.radius = 0: must be positive"),
    ("body.mass=-2", "body.mass = -2: must be positive"),
    ("body.size=[0.7,0,0.16]", "body.size = 0: must be positive"),
    ("layout.a=0.15", "layout.a = 0.15: the steered corner wheel"),
    ("layout.track=0.5", "layout.track = 0.5: the wheels and steering yokes"),
    ("rocker.pivot_y=0.2", "rocker.pivot_y = 0.2: the rocker and bogie beams would overlap the body"),
    ("bogie.pivot_x=0.45", "bogie.pivot_x = 0.45: the bogie pivot must lie between"),
    ("bogie.pivot_z=-0.3", "bogie.pivot_z = -0.3: outside the rocker's reach"),
    ("rocker.pivot_x=0.3", "rocker.pivot_x = 0.3: the rocker pivot must lie between"),
    ("steer.lower=1.5", "steer.lower = 1.5: greater than steer.upper"),
    ("arm.joints.2.lower=0.1", "arm.joints.2.lower = 0.1: the zero configuration"),
    ("arm.joints.3.upper=-0.1", "arm.joints.3.upper = -0.1: the zero configuration"),
    ("arm.joints.5.d=0.02", "arm.joints.5.d = 0.02: must exceed the tool's height"),
    ("steer.height=0.09", "steer.height = 0.09: the steering top plate would cut the wheel"),
    ("body.center_z=-0.3", "body.center_z = -0.3: the body's bottom"),
    ("wheel.tread_radius=0.12", "wheel.tread_radius = 0.12: must be less than wheel.radius"),
    ("wheel.grousers=2.5", "wheel.grousers = 2.5: must be integer"),
    ("arm.mount=[0.5,0,0.13]", "arm.mount = [0.5,0,0.13]: the arm base must stand on the deck"),
    ("wheel.color=1", "--set wheel.color: unknown key"),
    ("arm.joints.6.d=1", "--set arm.joints.6.d: no element 6"),
]


def test_bad_parameters(tmp):
    for assignment, expected in BAD:
        proc = run("paper", "--out", str(tmp / "bad"), "--set", assignment)
        line = proc.stderr.strip()
        check(proc.returncode == 2 and "\n" not in line and expected in line,
              "--set %s: exit %d, '%s'" % (assignment, proc.returncode, line))
    check(not (tmp / "bad").exists(), "nothing is written when a parameter is bad")


def test_bad_files(tmp):
    params = json.loads((ROOT / "presets" / "paper.json").read_text())
    params["wheel"]["colour"] = "red"
    f = tmp / "unknown_key.json"
    f.write_text(json.dumps(params))
    proc = run(str(f), "--out", str(tmp / "x"))
    check(proc.returncode == 2 and "wheel.colour: unknown key" in proc.stderr and proc.stderr.count("\n") == 1,
          "unknown key in a file: %s" % proc.stderr.strip())
    del params["wheel"]["colour"], params["body"]["mass"]
    f.write_text(json.dumps(params))
    proc = run(str(f), "--out", str(tmp / "x"))
    check(proc.returncode == 2 and "body.mass: missing" in proc.stderr, "missing key: %s" % proc.stderr.strip())
    f.write_text('{"name": "x",\n  "wheel": }')
    proc = run(str(f), "--out", str(tmp / "x"))
    check(proc.returncode == 2 and "unknown_key.json:2: not valid JSON" in proc.stderr,
          "malformed JSON names the line: %s" % proc.stderr.strip())
    proc = run("no_such_preset")
    check(proc.returncode == 2 and "no_such_preset: no such preset" in proc.stderr, "unknown preset: %s"
          % proc.stderr.strip())
    proc = run("--help")
    check(proc.returncode == 0 and "--set" in proc.stdout and "--out" in proc.stdout, "--help")


def test_no_arm(tmp):
    urdf = generate(tmp / "noarm", "paper", "arm=null")
    _, links, joints = parse(urdf)
    check(not any(n.startswith("arm") or n == "tool" for n in list(links) + list(joints)) and len(links) == 15,
          "arm=null: no arm links or joints, 15 links")


def without_comments_and_sensors(text):
    """`text` without its XML comments and its <sensors> element (a URDF's rover part, compared as lines)."""
    text = re.sub(r"<!--.*?-->\n?", "", text, flags=re.S)
    text = re.sub(r"[ \t]*<sensors>.*?</sensors>\n", "", text, flags=re.S)
    return text


def test_the_sensor_carrier_is_the_paper_rover(tmp):
    """urdf/rover_sensors.urdf is urdf/rover.urdf with a <sensors> element (kept in step by hand)."""
    carrier = (ROOT / "urdf" / "rover_sensors.urdf").read_text()
    paper = (ROOT / "urdf" / "rover.urdf").read_text()
    check("<sensors>" in carrier and "<sensors>" not in paper, "rover_sensors.urdf declares sensors, rover.urdf none")
    check(without_comments_and_sensors(carrier) == without_comments_and_sensors(paper),
          "rover_sensors.urdf is rover.urdf but for its <sensors> and comments (copy rover.urdf again after "
          "regenerating it)")


def main():
    with tempfile.TemporaryDirectory(prefix="generate_rover_test.") as d:
        tmp = pathlib.Path(d)
        for name, fn in sorted(globals().items()):
            if name.startswith("test_"):
                fn(tmp)
    print("%d failed" % len(failures) if failures else "all passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
