#!/usr/bin/env python3
"""Writes a rover URDF and its visual meshes from one parameter set (a preset of presets/ or a JSON file).

Every number of the URDF follows from the parameters: joint origins from the wheelbase, track and pivot
positions; collision boxes and cylinders from the part sizes; inertias from those collision primitives at
uniform density (with the parallel-axis theorem); the arm's joint origins from its DH rows. docs/robot.md
lists the parameters, their units and the checks. Python standard library only; the output is
deterministic (fixed segment counts and number formats).

usage: scripts/generate_rover.py PRESET|PARAMS.json [--set KEY=VALUE ...] [--out DIR]
exit status: 0 written, 2 bad parameters or usage (one line naming the parameter and its value).
"""

import argparse
import json
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PRESET_DIR = os.path.join(ROOT, "presets")
TOOL = "scripts/generate_rover.py"
SEGMENTS = 32
TOL = 1e-9  # m: contact allowed, overlap not


class ParamError(Exception):
    """Bad parameter: the message names the parameter and its value."""


# ---- parameters ---------------------------------------------------------------------------------------
NUM, INT, VEC3, TEXT = "number", "integer", "3 numbers", "text"
LIMITS = {"lower": NUM, "upper": NUM, "effort": NUM, "velocity": NUM}
SCHEMA = {
    "name": TEXT,
    "description": TEXT,
    "wheel": {"radius": NUM, "width": NUM, "mass": NUM, "tread_radius": NUM, "grousers": INT,
              "grouser_thickness": NUM, "hub_radius": NUM, "hub_width": NUM, "torque": NUM, "speed": NUM},
    "layout": {"a": NUM, "c": NUM, "track": NUM, "pivot_height": NUM},
    "rocker": dict({"pivot_x": NUM, "pivot_y": NUM, "mass": NUM, "beam": NUM}, **LIMITS),
    "bogie": dict({"pivot_x": NUM, "pivot_z": NUM, "mass": NUM, "beam": NUM}, **LIMITS),
    "steer": dict({"height": NUM, "mass": NUM, "housing": VEC3, "plate": NUM, "yoke": NUM, "yoke_width": NUM},
                  **LIMITS),
    "body": {"size": VEC3, "center_z": NUM, "mass": NUM, "differential_x": NUM},
    "arm": {"mount": VEC3, "base_size": VEC3, "base_mass": NUM, "joints": "list", "tool_size": VEC3,
            "tool_mass": NUM},
    "mesh": {"detail_scale": NUM},
}
ARM_JOINT = dict({"d": NUM, "a": NUM, "alpha_deg": NUM, "mass": NUM, "section": NUM}, **LIMITS)


def shown(value):
    return json.dumps(value, separators=(",", ":"))


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def check_type(key, kind, value):
    ok = {
        NUM: is_number(value),
        INT: isinstance(value, int) and not isinstance(value, bool),
        VEC3: isinstance(value, list) and len(value) == 3 and all(is_number(v) for v in value),
        TEXT: isinstance(value, str),
        "list": isinstance(value, list),
    }[kind]
    if not ok:
        raise ParamError("%s = %s: must be %s" % (key, shown(value), "a finite number" if kind == NUM else kind))


def check_group(prefix, schema, data):
    """Every key of `schema` present with its type, no other key."""
    if not isinstance(data, dict):
        raise ParamError("%s = %s: must be an object" % (prefix or "parameters", shown(data)))
    for key in data:
        if key not in schema:
            raise ParamError("%s: unknown key (known: %s)" % (prefix + key, ", ".join(sorted(schema))))
    for key, kind in schema.items():
        path = prefix + key
        if key not in data:
            raise ParamError("%s: missing" % path)
        if path == "arm" and data[key] is None:
            continue  # a rover without an arm
        if isinstance(kind, dict):
            check_group(path + ".", kind, data[key])
        else:
            check_type(path, kind, data[key])
    if prefix == "arm.":
        if not data["joints"]:
            raise ParamError("arm.joints = []: an arm needs at least one joint (or set arm to null)")
        for i, row in enumerate(data["joints"]):
            check_group("arm.joints.%d." % (i + 1), ARM_JOINT, row)


def apply_set(params, assignment):
    """--set KEY=VALUE: KEY is a dotted path (arm joints by number from 1), VALUE a JSON value."""
    key, sep, text = assignment.partition("=")
    if not sep or not key:
        raise ParamError("--set %s: expected KEY=VALUE" % assignment)
    try:
        value = json.loads(text)
    except ValueError:
        value = text  # a bare word, e.g. a name
    parts = key.split(".")
    node = params
    for depth, part in enumerate(parts):
        last = depth == len(parts) - 1
        if isinstance(node, list):
            if not part.isdigit() or not 1 <= int(part) <= len(node):
                raise ParamError("--set %s: no element %s (1..%d)" % (key, part, len(node)))
            index = int(part) - 1
        elif isinstance(node, dict):
            if part not in node:
                raise ParamError("--set %s: unknown key" % key)
            index = part
        else:
            raise ParamError("--set %s: '%s' has no keys" % (key, ".".join(parts[:depth])))
        if last:
            node[index] = value
        else:
            node = node[index]


def load_params(source, assignments):
    path = source if source.endswith(".json") or os.sep in source else os.path.join(PRESET_DIR, source + ".json")
    if not os.path.isfile(path):
        known = sorted(f[:-5] for f in os.listdir(PRESET_DIR) if f.endswith(".json"))
        raise ParamError("%s: no such preset or file (presets: %s)" % (source, ", ".join(known)))
    with open(path, encoding="utf-8") as f:
        try:
            params = json.load(f)
        except ValueError as e:
            raise ParamError("%s:%d: not valid JSON: %s" % (path, e.lineno, e.msg))
    try:
        check_group("", SCHEMA, params)
    except ParamError as e:
        raise ParamError("%s: %s" % (path, e))
    for assignment in assignments:
        apply_set(params, assignment)
    check_group("", SCHEMA, params)
    from_presets = os.path.dirname(os.path.abspath(path)) == os.path.abspath(PRESET_DIR)
    return os.path.splitext(os.path.basename(path))[0], from_presets, params


# ---- small vector helpers ---------------------------------------------------------------------------------
def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def mat_vec(m, v):
    (a, b, c), (d, e, f), (g, h, i) = m
    return (a * v[0] + b * v[1] + c * v[2], d * v[0] + e * v[1] + f * v[2], g * v[0] + h * v[1] + i * v[2])


def mat_mul(a, b):
    return tuple(tuple(sum(a[r][k] * b[k][c] for k in range(3)) for c in range(3)) for r in range(3))


def transpose(m):
    return tuple(tuple(m[c][r] for c in range(3)) for r in range(3))


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return ((1, 0, 0), (0, c, -s), (0, s, c))


def rot_y(t):
    c, s = math.cos(t), math.sin(t)
    return ((c, 0, s), (0, 1, 0), (-s, 0, c))


IDENTITY = ((1, 0, 0), (0, 1, 0), (0, 0, 1))
Z_TO_Y = rot_x(-math.pi / 2)  # maps the local z axis onto +y


# ---- collision primitives and their inertia -----------------------------------------------------------------
class Box:
    """A collision box: size (m), centre (m) and pitch about y (rad) in its link frame."""

    def __init__(self, size, center, pitch=0.0):
        self.size, self.center, self.pitch = tuple(size), tuple(center), pitch

    def volume(self):
        return self.size[0] * self.size[1] * self.size[2]

    def inertia(self, mass):
        x, y, z = self.size
        d = (mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12, mass * (x * x + y * y) / 12)
        r = rot_y(self.pitch)
        return mat_mul(mat_mul(r, tuple(tuple(d[i] if i == j else 0.0 for j in range(3)) for i in range(3))),
                       transpose(r))

    def mirrored(self):
        return Box(self.size, (self.center[0], -self.center[1], self.center[2]), self.pitch)


def rounded(v):
    """Each coordinate rounded to the URDF's 10 significant digits."""
    return tuple(float(num(c)) for c in v)


def beam_box(start, end, section):
    """A box of square `section` from `start` to `end` in the x-z plane of its link frame (y of start)."""
    dx, dz = end[0] - start[0], end[2] - start[2]
    length = math.sqrt(dx * dx + dz * dz)
    pitch = -math.atan(dz / dx) if dx != 0 else -math.pi / 2
    center = ((start[0] + end[0]) / 2, start[1], (start[2] + end[2]) / 2)
    return Box((length, section, section), center, pitch)


def mass_properties(mass, boxes):
    """Centre of mass and inertia about it of `mass` spread uniformly over `boxes` (overlaps count twice)."""
    total = sum(b.volume() for b in boxes)
    shares = [mass * b.volume() / total for b in boxes]
    com = tuple(sum(m * b.center[k] for m, b in zip(shares, boxes)) / mass for k in range(3))
    inertia = [[0.0] * 3 for _ in range(3)]
    for m, b in zip(shares, boxes):
        own = b.inertia(m)
        d = sub(b.center, com)
        dd = d[0] ** 2 + d[1] ** 2 + d[2] ** 2
        for i in range(3):
            for j in range(3):
                inertia[i][j] += own[i][j] + m * ((dd if i == j else 0.0) - d[i] * d[j])
    return com, inertia


# ---- the rover's geometry ----------------------------------------------------------------------------------
class Rover:
    """Everything the URDF and the meshes need, derived once from the parameters."""

    def __init__(self, p):
        w, lay, rk, bg, st, body = p["wheel"], p["layout"], p["rocker"], p["bogie"], p["steer"], p["body"]
        self.p = p
        self.k = p["mesh"]["detail_scale"]
        self.wheel_z = -lay["pivot_height"]  # wheel centres in base_link
        self.side_y = lay["track"] / 2 - rk["pivot_y"]  # wheel centres from the rocker/bogie plane
        # joint origins (parent frames): rocker in base_link, bogie in rocker, steering tops and middle wheel;
        # rounded as the URDF prints them, so that the angles below follow from the printed numbers
        self.rocker_origin = rounded((rk["pivot_x"], rk["pivot_y"], 0.0))
        self.bogie_origin = rounded((bg["pivot_x"] - rk["pivot_x"], 0.0, bg["pivot_z"]))
        self.front_steer = rounded((lay["a"] - bg["pivot_x"], self.side_y, self.wheel_z + st["height"] - bg["pivot_z"]))
        self.middle_wheel = rounded((-bg["pivot_x"], self.side_y, self.wheel_z - bg["pivot_z"]))
        self.rear_steer = rounded((-lay["c"] - rk["pivot_x"], self.side_y, self.wheel_z + st["height"]))
        self.housing_lift = st["plate"] + st["housing"][2] / 2  # steering top to the housing centre
        # collision boxes (left side; the right side mirrors y)
        rear_beam, rear_housing = self.steering_arm_boxes(self.rear_steer, rk["beam"])
        self.rocker_boxes = [rear_beam, beam_box((0.0, 0.0, 0.0), self.bogie_origin, rk["beam"]), rear_housing]
        mid = self.middle_wheel
        front_beam, front_housing = self.steering_arm_boxes(self.front_steer, bg["beam"])
        self.bogie_boxes = [front_beam, beam_box((0.0, 0.0, 0.0), (mid[0], 0.0, mid[2]), bg["beam"]), front_housing]
        plate_y = w["hub_width"] + 2 * st["yoke"]
        self.knuckle_boxes = [Box((st["housing"][0], plate_y, st["plate"]), (0.0, 0.0, st["plate"] / 2))]
        side_z = (st["plate"] / 2 - st["height"]) / 2
        side = Box((st["yoke_width"], st["yoke"], st["plate"] / 2 + st["height"]),
                   (0.0, w["hub_width"] / 2 + st["yoke"] / 2, side_z))
        self.knuckle_boxes += [side, side.mirrored()]
        self.body_box = Box(body["size"], (0.0, 0.0, body["center_z"]))
        self.arm = p["arm"]
        if self.arm:
            self.arm_base_box = Box(self.arm["base_size"], (0.0, 0.0, self.arm["base_size"][2] / 2))
            self.arm_boxes = [self.arm_link_box(i) for i in range(len(self.arm["joints"]))]
            t = self.arm["tool_size"]
            self.tool_box = Box(t, (0.0, 0.0, -t[2] / 2))

    def steering_arm_boxes(self, top, section):
        """Beam from the link's pivot to the housing over a steering axis, and the housing."""
        hz = rounded((top[2] + self.housing_lift,))[0]
        return (beam_box((0.0, 0.0, 0.0), (top[0], 0.0, hz), section),
                Box(self.p["steer"]["housing"], (top[0], top[1], hz)))

    def arm_link_box(self, i):
        rows = self.arm["joints"]
        row, s = rows[i], rows[i]["section"]
        if row["a"] != 0:  # along x of the joint frame, at height d
            return Box((abs(row["a"]), s, s), (row["a"] / 2, 0.0, row["d"]))
        if i == 0:  # the column standing on the turntable
            h = self.arm["base_size"][2]
            return Box((s, s, row["d"]), (0.0, 0.0, h + row["d"] / 2))
        if i == len(rows) - 1:  # up to the tool
            length = row["d"] - self.arm["tool_size"][2]
            return Box((s, s, length), (0.0, 0.0, length / 2))
        if row["d"] != 0:
            return Box((s, s, abs(row["d"])), (0.0, 0.0, row["d"] / 2))
        return Box((s, s, s), (0.0, 0.0, 0.0))

    def middle_wheel_centre(self):
        """Wheel 2's centre in base_link at the zero configuration, through the rocker and bogie origins."""
        return add(add(self.rocker_origin, self.bogie_origin), self.middle_wheel)


# ---- checks -----------------------------------------------------------------------------------------------
def fail(key, value, why):
    raise ParamError("%s = %s: %s" % (key, shown(value), why))


def check_params(p):
    positive = []
    for group in ("wheel", "layout", "rocker", "bogie", "steer", "body"):
        for key, kind in SCHEMA[group].items():
            if key in ("pivot_x", "pivot_z", "center_z", "differential_x", "lower", "upper"):
                continue
            if kind == NUM:
                positive.append(("%s.%s" % (group, key), p[group][key]))
            elif kind == VEC3:
                positive += [("%s.%s" % (group, key), v) for v in p[group][key]]
    positive.append(("mesh.detail_scale", p["mesh"]["detail_scale"]))
    if p["arm"]:
        arm = p["arm"]
        positive += [("arm.base_size", v) for v in arm["base_size"]] + [("arm.tool_size", v) for v in arm["tool_size"]]
        positive += [("arm.base_mass", arm["base_mass"]), ("arm.tool_mass", arm["tool_mass"])]
        for i, row in enumerate(arm["joints"]):
            positive += [("arm.joints.%d.%s" % (i + 1, k), row[k]) for k in ("mass", "section", "effort", "velocity")]
    for key, value in positive:
        if not value > 0:
            fail(key, value, "must be positive")
    check_limits(p)
    w, lay, rk, bg, st, body = p["wheel"], p["layout"], p["rocker"], p["bogie"], p["steer"], p["body"]
    if p["wheel"]["grousers"] < 0:
        fail("wheel.grousers", w["grousers"], "must be 0 or more")
    if not w["tread_radius"] < w["radius"]:
        fail("wheel.tread_radius", w["tread_radius"], "must be less than wheel.radius (%g m)" % w["radius"])
    if not w["hub_radius"] < w["tread_radius"]:
        fail("wheel.hub_radius", w["hub_radius"], "must be less than wheel.tread_radius (%g m)" % w["tread_radius"])
    if w["hub_width"] < w["width"]:
        fail("wheel.hub_width", w["hub_width"], "must be at least wheel.width (%g m)" % w["width"])
    # along each side: a corner wheel steered to any angle sweeps a circle of this radius about its axis
    sweep = math.hypot(w["radius"], w["hub_width"] / 2)
    for key in ("a", "c"):
        if lay[key] < w["radius"] + sweep - TOL:
            fail("layout." + key, lay[key], "the steered corner wheel (sweep radius %.4g m) would hit the middle "
                 "wheel: needs at least %.4g m" % (sweep, w["radius"] + sweep))
    if not 0 < bg["pivot_x"] < lay["a"]:
        fail("bogie.pivot_x", bg["pivot_x"], "the bogie pivot must lie between the middle (0) and front (a = %g m) "
             "axles" % lay["a"])
    if not -lay["c"] < rk["pivot_x"] < bg["pivot_x"]:
        fail("rocker.pivot_x", rk["pivot_x"], "the rocker pivot must lie between the rear axle (-c = %g m) and the "
             "bogie pivot (%g m)" % (-lay["c"], bg["pivot_x"]))
    if not -lay["pivot_height"] < bg["pivot_z"] < 0:
        fail("bogie.pivot_z", bg["pivot_z"], "outside the rocker's reach: the bogie pivot must lie below the rocker "
             "pivot (0) and above the wheel centres (%g m)" % -lay["pivot_height"])
    if st["height"] < w["radius"] + TOL:
        fail("steer.height", st["height"], "the steering top plate would cut the wheel: must exceed wheel.radius "
             "(%g m)" % w["radius"])
    if st["housing"][0] < st["yoke_width"]:
        fail("steer.yoke_width", st["yoke_width"], "must not exceed steer.housing x (%g m)" % st["housing"][0])
    half_body = body["size"][1] / 2
    if rk["pivot_y"] - max(rk["beam"], bg["beam"]) / 2 < half_body - TOL:
        fail("rocker.pivot_y", rk["pivot_y"], "the rocker and bogie beams would overlap the body (half width %g m)"
             % half_body)
    inner = lay["track"] / 2 - w["hub_width"] / 2 - st["yoke"]  # inner face of a wheel with its steering yoke
    beams = rk["pivot_y"] + max(rk["beam"], bg["beam"]) / 2
    if inner < beams - TOL:
        fail("layout.track", lay["track"], "the wheels and steering yokes (inner face at y = %.4g m) would overlap "
             "the rocker and bogie beams (outer face at y = %.4g m)" % (inner, beams))
    # the body lies inside the beams (rocker.pivot_y check) and the wheels outside them (layout.track check)
    bottom = body["center_z"] - body["size"][2] / 2
    rover = Rover(p)
    middle = rover.middle_wheel_centre()
    if abs(middle[0]) > TOL:  # a and c are measured from the middle axle: this holds by construction
        fail("bogie.pivot_x", bg["pivot_x"], "the middle wheels must be at x = 0 of base_link, are at %g" % middle[0])
    ground = rover.wheel_z - w["radius"]
    if bottom < ground + TOL:
        fail("body.center_z", body["center_z"], "the body's bottom (z = %g m) must be above the ground (%g m)"
             % (bottom, ground))
    if p["arm"]:
        check_arm(p)
    return rover


def check_limits(p):
    groups = [("rocker", p["rocker"]), ("bogie", p["bogie"]), ("steer", p["steer"])]
    if p["arm"]:
        groups += [("arm.joints.%d" % (i + 1), row) for i, row in enumerate(p["arm"]["joints"])]
    for name, g in groups:
        if g["lower"] > g["upper"]:
            fail(name + ".lower", g["lower"], "greater than %s.upper (%g)" % (name, g["upper"]))
        for key, outside in (("lower", g["lower"] > 0), ("upper", g["upper"] < 0)):
            if outside:
                fail(name + "." + key, g[key], "the zero configuration (0) must be within [lower, upper] = "
                     "[%g, %g]" % (g["lower"], g["upper"]))


def check_arm(p):
    arm, body = p["arm"], p["body"]
    top = body["center_z"] + body["size"][2] / 2
    m = arm["mount"]
    if m[2] < top - TOL:
        fail("arm.mount", m, "the arm base must stand on the deck (z >= %g m)" % top)
    if abs(m[0]) > body["size"][0] / 2 or abs(m[1]) > body["size"][1] / 2:
        fail("arm.mount", m, "the arm base must stand on the deck (|x| <= %g, |y| <= %g m)"
             % (body["size"][0] / 2, body["size"][1] / 2))
    last = arm["joints"][-1]
    if last["a"] == 0 and last["d"] <= arm["tool_size"][2]:
        fail("arm.joints.%d.d" % len(arm["joints"]), last["d"], "must exceed the tool's height arm.tool_size z "
             "(%g m)" % arm["tool_size"][2])


# ---- URDF text --------------------------------------------------------------------------------------------
def num(x):
    s = "%.10g" % x
    return "0" if s == "-0" or float(s) == 0 else s


def angle(x):
    return "0" if x == 0 else repr(float(x))


def vec(v):
    return " ".join(num(c) for c in v)


def inertial_xml(mass, com, inertia):
    scale = inertia[0][0] + inertia[1][1] + inertia[2][2]
    clean = [[0.0 if abs(inertia[i][j]) < 1e-12 * scale else inertia[i][j] for j in range(3)] for i in range(3)]
    return ['    <inertial>',
            '      <origin xyz="%s" rpy="0 0 0"/>' % vec(com),
            '      <mass value="%s"/>' % num(mass),
            '      <inertia ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"/>'
            % tuple(num(clean[i][j]) for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))),
            '    </inertial>']


def link_xml(name, mass, boxes, mesh, material, mesh_dir, wheel=None):
    if wheel:
        r, h = wheel
        side = mass * (3 * r * r + h * h) / 12
        lines = inertial_xml(mass, (0.0, 0.0, 0.0), ((side, 0, 0), (0, mass * r * r / 2, 0), (0, 0, side)))
    else:
        com, inertia = mass_properties(mass, boxes)
        lines = inertial_xml(mass, com, inertia)
    lines = ['  <link name="%s">' % name] + lines + [
        '    <visual>',
        '      <origin xyz="0 0 0" rpy="0 0 0"/>',
        '      <geometry><mesh filename="%s/%s.ply"/></geometry>' % (mesh_dir, mesh),
        '      <material name="%s"/>' % material,
        '    </visual>']
    if wheel:
        lines += ['    <collision>',
                  '      <origin xyz="0 0 0" rpy="%s 0 0"/>' % angle(math.pi / 2),
                  '      <geometry><cylinder radius="%s" length="%s"/></geometry>' % (num(wheel[0]), num(wheel[1])),
                  '    </collision>']
    for b in boxes:
        lines += ['    <collision>',
                  '      <origin xyz="%s" rpy="0 %s 0"/>' % (vec(b.center), angle(b.pitch)),
                  '      <geometry><box size="%s"/></geometry>' % vec(b.size),
                  '    </collision>']
    return lines + ['  </link>', '']


def joint_xml(name, kind, parent, child, xyz, rpy=(0.0, 0.0, 0.0), axis=None, limits=None, extra=(), comment=None):
    lines = ['  <!-- %s -->' % comment] if comment else []
    lines += ['  <joint name="%s" type="%s">' % (name, kind),
              '    <parent link="%s"/>' % parent,
              '    <child link="%s"/>' % child,
              '    <origin xyz="%s" rpy="%s"/>' % (vec(xyz), " ".join(angle(a) for a in rpy))]
    if axis:
        lines.append('    <axis xyz="%s"/>' % axis)
    if limits:
        lines.append('    <limit %s/>' % " ".join('%s="%s"' % (k, num(v)) for k, v in limits))
    return lines + list(extra) + ['  </joint>', '']


def limit_pairs(g, keys=("lower", "upper", "effort", "velocity")):
    return [(k, g[k]) for k in keys]


def mirror(v):
    return (v[0], -v[1], v[2])


def urdf_text(rover, source, mesh_dir):
    p = rover.p
    w, rk, bg, st, body = p["wheel"], p["rocker"], p["bogie"], p["steer"], p["body"]
    out = ['<?xml version="1.0"?>',
           '<!-- %s: %s.' % (p["name"], p["description"]),
           '     Generated by %s from presets/%s.json: edit the preset and regenerate, not this file.' % (TOOL, source)
           if source else '',
           '     Units: m, rad, kg, kg m^2. base_link: x forward, y left, z up; origin between the middle wheel',
           '     axles at the rocker pivot height. Wheels numbered as Table 2: 1 FL, 2 ML, 3 RL, 4 RR, 5 MR, 6 FR.',
           '     Inertias: uniform density over the collision primitives. docs/robot.md documents the parameters. -->',
           '<robot name="%s">' % p["name"]]
    out = [line for line in out if line]
    out += ['  <material name="aluminium"><color rgba="0.75 0.76 0.78 1"/></material>',
            '  <material name="dark_grey"><color rgba="0.25 0.25 0.27 1"/></material>',
            '  <material name="rubber"><color rgba="0.08 0.08 0.08 1"/></material>',
            '  <material name="orange"><color rgba="0.95 0.45 0.1 1"/></material>', '']
    out += link_xml("base_link", body["mass"], [rover.body_box], "body", "aluminium", mesh_dir)
    for side, flip in (("left", lambda b: b), ("right", Box.mirrored)):
        out += link_xml("rocker_" + side, rk["mass"], [flip(b) for b in rover.rocker_boxes], "rocker_" + side,
                        "aluminium", mesh_dir)
    for side, flip in (("left", lambda b: b), ("right", Box.mirrored)):
        out += link_xml("bogie_" + side, bg["mass"], [flip(b) for b in rover.bogie_boxes], "bogie_" + side,
                        "aluminium", mesh_dir)
    for n in (1, 3, 4, 6):
        out += link_xml("steer_%d" % n, st["mass"], rover.knuckle_boxes, "steer_knuckle", "dark_grey", mesh_dir)
    for n in range(1, 7):
        out += link_xml("wheel_%d" % n, w["mass"], [], "wheel", "rubber", mesh_dir, wheel=(w["radius"], w["width"]))
    if rover.arm:
        arm = rover.arm
        out += link_xml("arm_base", arm["base_mass"], [rover.arm_base_box], "arm_base", "dark_grey", mesh_dir)
        last = len(arm["joints"])
        for i, row in enumerate(arm["joints"]):
            out += link_xml("arm_link_%d" % (i + 1), row["mass"], [rover.arm_boxes[i]], "arm_link_%d" % (i + 1),
                            "dark_grey" if i + 1 == last else "orange", mesh_dir)
        out += link_xml("tool", arm["tool_mass"], [rover.tool_box], "tool", "dark_grey", mesh_dir)
    out += joints_xml(rover)
    # last, so that the numbering of the numeric attributes before it (test/fuzz/urdf_values) is unchanged
    out += [''] + description_xml(p)[:-1]
    out.append('</robot>')
    return "\n".join(out) + "\n"


def joints_xml(rover):
    p = rover.p
    w, lay, rk, bg, st = p["wheel"], p["layout"], p["rocker"], p["bogie"], p["steer"]
    wheel_limits = [("effort", w["torque"]), ("velocity", w["speed"])]
    out = joint_xml("rocker_left_joint", "revolute", "base_link", "rocker_left", rover.rocker_origin, axis="0 1 0",
                    limits=limit_pairs(rk), comment="rocker pivot: %g m ahead of the middle axle, %g m above the "
                    "wheel centres" % (rk["pivot_x"], lay["pivot_height"]))
    out += joint_xml("rocker_right_joint", "revolute", "base_link", "rocker_right", mirror(rover.rocker_origin),
                     axis="0 1 0", limits=limit_pairs(rk),
                     extra=['    <mimic joint="rocker_left_joint" multiplier="-1" offset="0"/>'],
                     comment="the differential: q_right = -q_left (the simulator enforces it as a constraint)")
    for side in ("left", "right"):
        out += joint_xml("bogie_%s_joint" % side, "revolute", "rocker_" + side, "bogie_" + side, rover.bogie_origin,
                         axis="0 1 0", limits=limit_pairs(bg),
                         comment="bogie pivot: %g m ahead of the middle axle, %g m above the wheel centres"
                         % (bg["pivot_x"], bg["pivot_z"] + lay["pivot_height"]) if side == "left" else None)
    steer_limits = limit_pairs(st)
    parents = {1: ("bogie_left", rover.front_steer), 3: ("rocker_left", rover.rear_steer),
               4: ("rocker_right", mirror(rover.rear_steer)), 6: ("bogie_right", mirror(rover.front_steer))}
    middles = {2: ("bogie_left", rover.middle_wheel), 5: ("bogie_right", mirror(rover.middle_wheel))}
    for n in range(1, 7):
        if n in parents:
            parent, xyz = parents[n]
            out += joint_xml("steer_%d_joint" % n, "revolute", parent, "steer_%d" % n, xyz, axis="0 0 1",
                             limits=steer_limits,
                             comment="steering axes are vertical through the wheel centres" if n == 1 else None)
            out += joint_xml("wheel_%d_joint" % n, "continuous", "steer_%d" % n, "wheel_%d" % n,
                             (0.0, 0.0, -st["height"]), axis="0 1 0", limits=wheel_limits,
                             comment="wheel axes +y: a positive rate drives the rover forward (+x)" if n == 1 else None)
        else:
            parent, xyz = middles[n]
            out += joint_xml("wheel_%d_joint" % n, "continuous", parent, "wheel_%d" % n, xyz, axis="0 1 0",
                             limits=wheel_limits)
    if rover.arm:
        arm = rover.arm
        out += joint_xml("arm_mount_joint", "fixed", "base_link", "arm_base", arm["mount"],
                         comment="arm DH frame 0: on the deck, z up, x forward")
        rows = arm["joints"]
        for i, row in enumerate(rows):
            if i == 0:
                xyz, rpy = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
                comment = ("DH row i: arm_joint_i turns about z of DH frame i-1; the origin of arm_joint_{i+1} "
                           "is Tz(d_i) Tx(a_i) Rx(alpha_i)")
            else:
                xyz, rpy, comment = dh_origin(rows[i - 1]) + ("row %d" % i,)
            out += joint_xml("arm_joint_%d" % (i + 1), "revolute", "arm_base" if i == 0 else "arm_link_%d" % i,
                             "arm_link_%d" % (i + 1), xyz, rpy, axis="0 0 1", limits=limit_pairs(row),
                             comment=comment)
        xyz, rpy = dh_origin(rows[-1])
        out += joint_xml("tool_joint", "fixed", "arm_link_%d" % len(rows), "tool", xyz, rpy,
                         comment="row %d; the tool frame is DH frame %d" % (len(rows), len(rows)))
    return out[:-1]


def dh_origin(row):
    return (row["a"], 0.0, row["d"]), (math.radians(row["alpha_deg"]), 0.0, 0.0)


def description_xml(p):
    out = ['  <mobmanip_rover version="1">']
    for n in range(1, 7):
        steer = ' steer="steer_%d_joint"' % n if n in (1, 3, 4, 6) else ""
        out.append('    <wheel number="%d" joint="wheel_%d_joint"%s/>' % (n, n, steer))
    for part in ("rocker", "bogie"):
        for side in ("left", "right"):
            out.append('    <%s side="%s" joint="%s_%s_joint"/>' % (part, side, part, side))
    out.append('    <differential joint="rocker_right_joint"/>')
    if p["arm"]:
        out.append('    <arm base="arm_base" tool="tool">')
        out += ['      <joint name="arm_joint_%d"/>' % (i + 1) for i in range(len(p["arm"]["joints"]))]
        out.append('    </arm>')
    return out + ['  </mobmanip_rover>', '']


# ---- meshes -----------------------------------------------------------------------------------------------
class Mesh:
    """Triangles with per-corner normals, written as one PLY mesh."""

    def __init__(self):
        self.vertices = []  # (x, y, z)
        self.normals = []  # (nx, ny, nz)
        self.faces = []  # ((v, n), (v, n), (v, n)), 0-based

    def add_vertex(self, p):
        self.vertices.append(tuple(p))
        return len(self.vertices) - 1

    def add_normal(self, n):
        length = math.sqrt(n[0] ** 2 + n[1] ** 2 + n[2] ** 2)
        self.normals.append(tuple(c / length for c in n))
        return len(self.normals) - 1

    def add_flat_polygon(self, points, normal):
        """A convex planar polygon, counter-clockwise seen from the side `normal` points to."""
        n = self.add_normal(normal)
        ids = [self.add_vertex(p) for p in points]
        for i in range(1, len(ids) - 1):
            self.faces.append(((ids[0], n), (ids[i], n), (ids[i + 1], n)))

    def extend(self, other):
        v0, n0 = len(self.vertices), len(self.normals)
        self.vertices.extend(other.vertices)
        self.normals.extend(other.normals)
        self.faces += [((a + v0, na + n0), (b + v0, nb + n0), (c + v0, nc + n0))
                       for (a, na), (b, nb), (c, nc) in other.faces]
        return self

    def transformed(self, rotation, translation):
        out = Mesh()
        out.vertices = [add(mat_vec(rotation, v), translation) for v in self.vertices]
        out.normals = [mat_vec(rotation, n) for n in self.normals]
        out.faces = list(self.faces)
        return out

    def mirrored_y(self):
        """Reflection y -> -y, with the winding reversed so that faces still point outwards."""
        out = Mesh()
        out.vertices = [(x, -y, z) for x, y, z in self.vertices]
        out.normals = [(x, -y, z) for x, y, z in self.normals]
        out.faces = [(a, c, b) for a, b, c in self.faces]
        return out


def box(size, center=(0.0, 0.0, 0.0), rotation=IDENTITY):
    half = (size[0] / 2, size[1] / 2, size[2] / 2)
    m = Mesh()
    for axis in range(3):
        for sign in (1.0, -1.0):
            normal = [0.0, 0.0, 0.0]
            normal[axis] = sign
            u, v = (axis + 1) % 3, (axis + 2) % 3
            corners = []
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                q = [0.0, 0.0, 0.0]
                q[axis] = sign * half[axis]
                q[u] = du * half[u]
                q[v] = dv * half[v]
                corners.append(tuple(q))
            if sign < 0:
                corners.reverse()
            m.add_flat_polygon(corners, normal)
    return m.transformed(rotation, center)


def cylinder(radius, length, center=(0.0, 0.0, 0.0), rotation=IDENTITY, segments=SEGMENTS):
    """A closed cylinder about its local z axis, smooth sides and flat caps."""
    m = Mesh()
    h = length / 2
    ring = [(radius * math.cos(2 * math.pi * k / segments), radius * math.sin(2 * math.pi * k / segments))
            for k in range(segments)]
    bottom = [m.add_vertex((x, y, -h)) for x, y in ring]
    top = [m.add_vertex((x, y, h)) for x, y in ring]
    side = [m.add_normal((x, y, 0.0)) for x, y in ring]
    for k in range(segments):
        j = (k + 1) % segments
        m.faces.append(((bottom[k], side[k]), (bottom[j], side[j]), (top[j], side[j])))
        m.faces.append(((bottom[k], side[k]), (top[j], side[j]), (top[k], side[k])))
    m.add_flat_polygon([(x, y, h) for x, y in ring], (0.0, 0.0, 1.0))
    m.add_flat_polygon([(x, y, -h) for x, y in reversed(ring)], (0.0, 0.0, -1.0))
    return m.transformed(rotation, center)


def beam_mesh(start, end, section):
    """A box from `start` to `end` in the x-z plane (y of start), square section."""
    d = sub(end, start)
    length = math.sqrt(d[0] ** 2 + d[2] ** 2)
    center = ((start[0] + end[0]) / 2, start[1], (start[2] + end[2]) / 2)
    return box((length, section, section), center, rot_y(math.atan2(-d[2], d[0])))


def wheel_mesh(rover):
    w = rover.p["wheel"]
    m = Mesh()
    m.extend(cylinder(w["tread_radius"], w["width"], rotation=Z_TO_Y, segments=48))
    m.extend(cylinder(w["hub_radius"], w["hub_width"], rotation=Z_TO_Y, segments=24))
    grouser_height = w["radius"] - w["tread_radius"] + 0.002 * rover.k  # sunk into the rim
    r_mid = w["radius"] - grouser_height / 2
    for k in range(w["grousers"]):
        t = 2 * math.pi * k / w["grousers"]
        center = (r_mid * math.cos(t), 0.0, r_mid * math.sin(t))
        # the radial direction (cos t, 0, sin t) is the grouser's local x after a rotation of -t about y
        m.extend(box((grouser_height, w["width"], w["grouser_thickness"]), center, rot_y(-t)))
    return m


def body_mesh(rover):
    p, k = rover.p, rover.k
    body, rk = p["body"], p["rocker"]
    size, cz = body["size"], body["center_z"]
    m = Mesh()
    m.extend(box(size, (0.0, 0.0, cz)))
    top = cz + size[2] / 2
    x = body["differential_x"]
    # the differential bar across the deck, its pivot and the two links down to the rockers
    m.extend(box((0.04 * k, 2 * (rk["pivot_y"] + 0.02 * k), 0.02 * k), (x, 0.0, top + 0.03 * k)))
    m.extend(cylinder(0.02 * k, 0.03 * k, (x, 0.0, top + 0.01 * k)))
    for side in (1.0, -1.0):
        m.extend(box((0.02 * k, 0.02 * k, 0.12 * k), (x, side * (rk["pivot_y"] + 0.01 * k), top - 0.04 * k)))
        # rocker axle stubs out of the body sides
        m.extend(cylinder(0.02 * k, 0.05 * k, (rk["pivot_x"], side * (size[1] / 2 + 0.025 * k), 0.0),
                          rotation=Z_TO_Y, segments=16))
    # a sensor mast at the rear of the deck
    mast_x = -size[0] / 2 + 0.07 * k
    m.extend(box((0.03 * k, 0.03 * k, 0.20 * k), (mast_x, 0.0, top + 0.10 * k)))
    m.extend(box((0.06 * k, 0.12 * k, 0.04 * k), (mast_x, 0.0, top + 0.22 * k)))
    return m


def steering_arm_mesh(rover, at, section):
    """Beam from the link's pivot to the housing above a steering knuckle, a lateral arm out to it, the
    housing and its motor: `at` is the steering axis top in the carrying link frame (pivot at the origin)."""
    housing = rover.p["steer"]["housing"]
    k = rover.k
    m = Mesh()
    hz = rounded((at[2] + rover.housing_lift,))[0]
    m.extend(beam_mesh((0.0, 0.0, 0.0), (at[0], 0.0, hz), section))
    m.extend(box((section, at[1] + section / 2, housing[2]), (at[0], at[1] / 2, hz)))
    m.extend(box(housing, (at[0], at[1], hz)))
    m.extend(cylinder(0.02 * k, 0.04 * k, (at[0], at[1], at[2] + 0.07 * k)))  # steering motor
    return m


def suspension_mesh(rover, group, pivot, steer_top, beam_end):
    """A rocker or bogie: its pivot (radius, length at scale 1), the steering arm and the beam to `beam_end`."""
    k, beam = rover.k, rover.p[group]["beam"]
    m = Mesh()
    m.extend(cylinder(pivot[0] * k, pivot[1] * k, rotation=Z_TO_Y, segments=24))
    m.extend(steering_arm_mesh(rover, steer_top, beam))
    return m.extend(beam_mesh((0.0, 0.0, 0.0), beam_end, beam))


def bogie_pivot_mesh(rover, at):
    return cylinder(0.025 * rover.k, 0.05 * rover.k, at, rotation=Z_TO_Y, segments=24)


def rocker_mesh(rover):
    m = suspension_mesh(rover, "rocker", (0.03, 0.04), rover.rear_steer, rover.bogie_origin)
    return m.extend(bogie_pivot_mesh(rover, rover.bogie_origin))


def bogie_mesh(rover):
    k, mid = rover.k, rover.middle_wheel
    m = suspension_mesh(rover, "bogie", (0.025, 0.05), rover.front_steer, (mid[0], 0.0, mid[2]))
    # axle stub from the beam to the middle wheel's inner face
    inner_face = mid[1] - rover.p["wheel"]["width"] / 2
    return m.extend(cylinder(0.015 * k, inner_face + 0.02 * k, (mid[0], (inner_face - 0.02 * k) / 2, mid[2]),
                             rotation=Z_TO_Y, segments=16))


def knuckle_mesh(rover):
    """A yoke straddling the wheel: top plate under the steering housing, two plates down to the axle."""
    st = rover.p["steer"]
    m = Mesh()
    for b in rover.knuckle_boxes:
        m.extend(box(b.size, b.center))
    plate_y = rover.knuckle_boxes[0].size[1]
    m.extend(cylinder(0.45 * st["yoke_width"], plate_y, (0.0, 0.0, -st["height"]), rotation=Z_TO_Y, segments=16))
    return m


def arm_meshes(rover):
    """arm_base, arm_link_1..N and tool, each in its link frame."""
    arm, k = rover.arm, rover.k
    rows = arm["joints"]
    base = arm["base_size"]
    out = {"arm_base": cylinder(base[0] / 2, base[2], (0.0, 0.0, base[2] / 2), segments=40)}
    for i, row in enumerate(rows):
        s, a, d = row["section"], row["a"], row["d"]
        m = Mesh()
        if i == 0 and a == 0:  # a column on the turntable, a housing about the next joint's axis
            h = base[2]
            m.extend(cylinder(s * 4 / 9, d - h, (0.0, 0.0, h + (d - h) / 2)))
            m.extend(cylinder(s / 2, s, (0.0, 0.0, d), rotation=next_axis_rotation(row)))
        elif a != 0 and row["alpha_deg"] != 0:  # a wrist: housing, link, bearing about the next axis
            m.extend(box((abs(a), s, s), (a / 2, 0.0, d)))
            m.extend(cylinder(s / 2 + 0.005 * k, s + 0.02 * k, (0.0, 0.0, 0.0)))
            m.extend(cylinder(0.56 * s, 0.02 * k, (a, 0.01 * k, d), rotation=next_axis_rotation(row)))
        elif a != 0:  # a link along +x with a joint housing at each end
            radius = s / 2 + 0.01 * k
            m.extend(box((abs(a), s, s), (a / 2, 0.0, d)))
            m.extend(cylinder(radius, s + 0.02 * k, (0.0, 0.0, 0.0)))
            m.extend(cylinder(radius * 0.9, s + 0.02 * k, (a, 0.0, d)))
        else:  # along z: the collision box as a cylinder
            b = rover.arm_boxes[i]
            m.extend(cylinder(s / 2, b.size[2], b.center))
        out["arm_link_%d" % (i + 1)] = m
    t = arm["tool_size"]
    tool = Mesh()  # gripper: palm and two fingers, ending at the tool point (the tool frame origin)
    tool.extend(box((t[0], t[1], 0.4 * t[2]), (0.0, 0.0, -0.8 * t[2])))
    for side in (1.0, -1.0):
        tool.extend(box((t[0] * 2 / 3, t[1] / 8, 0.6 * t[2]), (0.0, side * t[1] * 5 / 16, -0.3 * t[2])))
    out["tool"] = tool
    return out


def next_axis_rotation(row):
    """The rotation taking z onto the next joint's axis, Rx(alpha) z, in this link's frame."""
    if row["alpha_deg"] == 0:
        return IDENTITY
    return Z_TO_Y if abs(row["alpha_deg"]) == 90 else rot_x(math.radians(row["alpha_deg"]))


def meshes(rover):
    out = {
        "wheel": wheel_mesh(rover),
        "body": body_mesh(rover),
        "rocker_left": rocker_mesh(rover),
        "bogie_left": bogie_mesh(rover),
        "steer_knuckle": knuckle_mesh(rover),
    }
    out["rocker_right"] = out["rocker_left"].mirrored_y()
    out["bogie_right"] = out["bogie_left"].mirrored_y()
    if rover.arm:
        out.update(arm_meshes(rover))
    return out


def ply_text(name, mesh):
    """ASCII PLY: one vertex per distinct (position, normal) pair of the faces, in order of first use, 6
    decimals (no "-0.000000"); faces as triangles of 0-based vertex indices. PLY because assimp reads it
    about 4x faster than OBJ (its OBJ reader fills a 16 MB buffer per file), which is most of a rover's load."""
    index, vertices, faces = {}, [], []
    for face in mesh.faces:
        ids = []
        for pair in face:
            if pair not in index:
                index[pair] = len(vertices)
                vertices.append(pair)
            ids.append(index[pair])
        faces.append(ids)
    lines = ["ply", "format ascii 1.0",
             "comment mobmanip rover mesh '%s', generated by %s; units: m, link frame" % (name, TOOL),
             "element vertex %d" % len(vertices),
             "property float x", "property float y", "property float z",
             "property float nx", "property float ny", "property float nz",
             "element face %d" % len(faces), "property list uchar int vertex_indices", "end_header"]
    position = ["%.6f %.6f %.6f" % v for v in mesh.vertices]
    normal = ["%.6f %.6f %.6f" % n for n in mesh.normals]
    lines += [position[v] + " " + normal[n] for v, n in vertices]
    lines += ["3 %d %d %d" % tuple(ids) for ids in faces]
    text = "\n".join(lines) + "\n"
    # no negative zero: at the start of a line and after a space
    return text.replace("\n-0.000000", "\n0.000000").replace(" -0.000000", " 0.000000")


# ---- output -----------------------------------------------------------------------------------------------
def write_complete(path, text):
    """The file is complete or absent: written beside it, then renamed. A file that has the text is left alone."""
    try:
        with open(path, encoding="ascii", newline="") as f:
            if f.read() == text:
                return
    except (OSError, UnicodeDecodeError):
        pass
    part = path + ".part"
    with open(part, "w", encoding="ascii", newline="\n") as f:
        f.write(text)
    os.replace(part, path)


def output_paths(stem, from_presets, out_root):
    """Preset paper keeps urdf/rover.urdf and meshes/*.ply; NAME writes urdf/NAME.urdf and meshes/NAME/."""
    if stem == "paper" and from_presets:
        return os.path.join(out_root, "urdf", "rover.urdf"), os.path.join(out_root, "meshes"), "../meshes"
    return (os.path.join(out_root, "urdf", stem + ".urdf"), os.path.join(out_root, "meshes", stem),
            "../meshes/" + stem)


def generate(source, assignments=(), out_root=ROOT, quiet=False):
    stem, from_presets, params = load_params(source, assignments)
    rover = check_params(params)
    urdf_path, mesh_dir, mesh_ref = output_paths(stem, from_presets, out_root)
    preset = stem if from_presets and not assignments else ""
    text = urdf_text(rover, preset, mesh_ref)
    parts = meshes(rover)
    os.makedirs(os.path.dirname(urdf_path), exist_ok=True)
    os.makedirs(mesh_dir, exist_ok=True)
    for name in sorted(parts):
        write_complete(os.path.join(mesh_dir, name + ".ply"), ply_text(name, parts[name]))
    write_complete(urdf_path, text)
    if not quiet:
        print("%s: %d links; %d meshes in %s" % (os.path.relpath(urdf_path), text.count("<link "), len(parts),
                                                 os.path.relpath(mesh_dir)))
    return urdf_path


def main(argv):
    ap = argparse.ArgumentParser(
        prog=TOOL, description=__doc__.split("\n\n")[0],
        epilog="Presets: %s. Keys: dotted paths of the JSON (e.g. wheel.radius, arm.joints.2.effort, arm=null)."
        % ", ".join(sorted(f[:-5] for f in os.listdir(PRESET_DIR) if f.endswith(".json"))))
    ap.add_argument("source", metavar="PRESET|PARAMS.json", help="a preset name of presets/ or a parameter file")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="override one parameter (VALUE as JSON: 0.12, [1,2,3], null); repeatable")
    ap.add_argument("--out", default=ROOT, metavar="DIR",
                    help="root of the output: DIR/urdf/ and DIR/meshes/ (default: the repository)")
    ap.add_argument("--quiet", action="store_true", help="print nothing on success")
    args = ap.parse_args(argv[1:])
    try:
        generate(args.source, args.set, args.out, args.quiet)
    except ParamError as e:
        print("generate_rover: %s" % e, file=sys.stderr)
        return 2
    except OSError as e:
        print("generate_rover: %s: %s" % (e.filename, e.strerror), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
