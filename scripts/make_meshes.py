#!/usr/bin/env python3
"""Generate the rover's visual meshes (meshes/*.obj) from simple solids.

Every mesh is in metres in its URDF link frame (docs/robot.md gives the frames); the dimensions below
must match urdf/rover.urdf. Output is deterministic: fixed segment counts, fixed number formatting and
no timestamps, so the committed files are exactly what this script writes.

Usage: scripts/make_meshes.py [OUTPUT_DIR]   (default: meshes/ next to this script's parent folder)
"""

import math
import os
import sys

# ---- dimensions shared with urdf/rover.urdf (m) ----------------------------------------------------
WHEEL_RADIUS = 0.10          # outer radius, grouser tips (the collision cylinder)
WHEEL_WIDTH = 0.08
TREAD_RADIUS = 0.092         # rim radius under the grousers
GROUSER_COUNT = 16
HUB_RADIUS = 0.03
HUB_WIDTH = 0.10

BODY_SIZE = (0.70, 0.44, 0.16)
BODY_CENTER = (0.0, 0.0, 0.05)

ROCKER_REAR_STEER = (-0.43, 0.08, -0.11)   # steer_3 axis top, rocker_left frame
ROCKER_BOGIE_PIVOT = (0.15, 0.0, -0.13)    # bogie_left pivot, rocker_left frame
BOGIE_FRONT_STEER = (0.20, 0.08, 0.02)     # steer_1 axis top, bogie_left frame
BOGIE_MIDDLE_WHEEL = (-0.20, 0.08, -0.12)  # wheel_2 centre, bogie_left frame
BEAM = 0.04                                # square section of the rocker and bogie beams
KNUCKLE_DROP = 0.14                        # steering axis top to wheel centre

ARM_L = (0.15, 0.35, 0.30, 0.08, 0.12)     # Table 1: l1 .. l5

SEGMENTS = 32


class Mesh:
    """Triangles with per-corner normals, written as one OBJ object."""

    def __init__(self):
        self.vertices = []  # (x, y, z)
        self.normals = []   # (nx, ny, nz)
        self.faces = []     # ((v, n), (v, n), (v, n)), 0-based

    def add_vertex(self, p):
        self.vertices.append(tuple(p))
        return len(self.vertices) - 1

    def add_normal(self, n):
        length = math.sqrt(n[0] ** 2 + n[1] ** 2 + n[2] ** 2)
        self.normals.append(tuple(c / length for c in n))
        return len(self.normals) - 1

    def add_triangle(self, corners):
        self.faces.append(tuple(corners))

    def add_flat_polygon(self, points, normal):
        """A convex planar polygon, counter-clockwise seen from the side `normal` points to."""
        n = self.add_normal(normal)
        ids = [self.add_vertex(p) for p in points]
        for i in range(1, len(ids) - 1):
            self.add_triangle(((ids[0], n), (ids[i], n), (ids[i + 1], n)))

    def extend(self, other):
        v0, n0 = len(self.vertices), len(self.normals)
        self.vertices.extend(other.vertices)
        self.normals.extend(other.normals)
        for face in other.faces:
            self.faces.append(tuple((v + v0, n + n0) for v, n in face))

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


# ---- small vector helpers ---------------------------------------------------------------------------
def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def mat_vec(m, v):
    return tuple(m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2] for r in range(3))


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return ((1, 0, 0), (0, c, -s), (0, s, c))


def rot_y(t):
    c, s = math.cos(t), math.sin(t)
    return ((c, 0, s), (0, 1, 0), (-s, 0, c))


IDENTITY = ((1, 0, 0), (0, 1, 0), (0, 0, 1))
Z_TO_Y = rot_x(-math.pi / 2)  # maps the local z axis onto +y


# ---- solids -----------------------------------------------------------------------------------------
def box(size, center=(0.0, 0.0, 0.0), rotation=IDENTITY):
    hx, hy, hz = size[0] / 2, size[1] / 2, size[2] / 2
    m = Mesh()
    for axis in range(3):
        for sign in (1.0, -1.0):
            normal = [0.0, 0.0, 0.0]
            normal[axis] = sign
            u, v = (axis + 1) % 3, (axis + 2) % 3
            half = (hx, hy, hz)
            corners = []
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis] = sign * half[axis]
                p[u] = du * half[u]
                p[v] = dv * half[v]
                corners.append(tuple(p))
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
        m.add_triangle(((bottom[k], side[k]), (bottom[j], side[j]), (top[j], side[j])))
        m.add_triangle(((bottom[k], side[k]), (top[j], side[j]), (top[k], side[k])))
    m.add_flat_polygon([(x, y, h) for x, y in ring], (0.0, 0.0, 1.0))
    m.add_flat_polygon([(x, y, -h) for x, y in reversed(ring)], (0.0, 0.0, -1.0))
    return m.transformed(rotation, center)


def beam(start, end, width=BEAM, height=BEAM):
    """A box from `start` to `end` in the x-z plane (y of start and end equal), section width x height."""
    d = sub(end, start)
    length = math.sqrt(d[0] ** 2 + d[2] ** 2)
    pitch = math.atan2(-d[2], d[0])  # rotation about y taking +x onto the beam direction
    center = ((start[0] + end[0]) / 2, start[1], (start[2] + end[2]) / 2)
    return box((length, width, height), center, rot_y(pitch))


# ---- the rover's parts ------------------------------------------------------------------------------
def wheel():
    m = Mesh()
    m.extend(cylinder(TREAD_RADIUS, WHEEL_WIDTH, rotation=Z_TO_Y, segments=48))
    m.extend(cylinder(HUB_RADIUS, HUB_WIDTH, rotation=Z_TO_Y, segments=24))
    grouser_height = WHEEL_RADIUS - TREAD_RADIUS + 0.002  # sunk 2 mm into the rim
    r_mid = WHEEL_RADIUS - grouser_height / 2
    for k in range(GROUSER_COUNT):
        t = 2 * math.pi * k / GROUSER_COUNT
        center = (r_mid * math.cos(t), 0.0, r_mid * math.sin(t))
        # radial direction (cos t, 0, sin t) is the grouser's local x after a rotation of -t about y
        m.extend(box((grouser_height, WHEEL_WIDTH, 0.012), center, rot_y(-t)))
    return m


def body():
    m = Mesh()
    m.extend(box(BODY_SIZE, BODY_CENTER))
    top = BODY_CENTER[2] + BODY_SIZE[2] / 2
    # differential bar across the deck, its pivot and the two links down to the rockers
    m.extend(box((0.04, 0.58, 0.02), (-0.15, 0.0, top + 0.03)))
    m.extend(cylinder(0.02, 0.03, (-0.15, 0.0, top + 0.01)))
    for side in (1.0, -1.0):
        m.extend(box((0.02, 0.02, 0.12), (-0.15, side * 0.28, top - 0.04)))
        # rocker axle stubs out of the body sides
        m.extend(cylinder(0.02, 0.05, (0.05, side * 0.245, 0.0), rotation=Z_TO_Y, segments=16))
    # a sensor mast at the rear of the deck
    m.extend(box((0.03, 0.03, 0.20), (-0.28, 0.0, top + 0.10)))
    m.extend(box((0.06, 0.12, 0.04), (-0.28, 0.0, top + 0.22)))
    return m


def steering_arm(at):
    """Beam from the link's pivot to the housing above a steering knuckle, a lateral arm out to it, the
    housing and its motor: `at` is the steering axis top in the carrying link frame (pivot at the origin)."""
    m = Mesh()
    housing_z = at[2] + 0.035
    m.extend(beam((0.0, 0.0, 0.0), (at[0], 0.0, housing_z)))
    m.extend(box((0.04, at[1] + 0.02, 0.03), (at[0], at[1] / 2, housing_z)))
    m.extend(box((0.06, 0.06, 0.03), (at[0], at[1], housing_z)))
    m.extend(cylinder(0.02, 0.04, (at[0], at[1], at[2] + 0.07)))  # steering motor
    return m


def rocker_left():
    m = Mesh()
    m.extend(cylinder(0.03, 0.04, rotation=Z_TO_Y, segments=24))
    m.extend(steering_arm(ROCKER_REAR_STEER))
    m.extend(beam((0.0, 0.0, 0.0), ROCKER_BOGIE_PIVOT))
    m.extend(cylinder(0.025, 0.05, ROCKER_BOGIE_PIVOT, rotation=Z_TO_Y, segments=24))
    return m


def bogie_left():
    m = Mesh()
    m.extend(cylinder(0.025, 0.05, rotation=Z_TO_Y, segments=24))
    m.extend(steering_arm(BOGIE_FRONT_STEER))
    mid = BOGIE_MIDDLE_WHEEL
    m.extend(beam((0.0, 0.0, 0.0), (mid[0], 0.0, mid[2])))
    # axle stub from the beam to the middle wheel's inner face
    inner_face = mid[1] - WHEEL_WIDTH / 2
    m.extend(cylinder(0.015, inner_face + 0.02, (mid[0], (inner_face - 0.02) / 2, mid[2]),
                      rotation=Z_TO_Y, segments=16))
    return m


def steer_knuckle():
    """A yoke straddling the wheel: top plate under the steering housing, two plates down to the axle."""
    m = Mesh()
    m.extend(box((0.06, 0.12, 0.02), (0.0, 0.0, 0.01)))
    for side in (1.0, -1.0):
        m.extend(box((0.04, 0.01, 0.15), (0.0, side * 0.055, -0.065)))
    m.extend(cylinder(0.018, 0.12, (0.0, 0.0, -KNUCKLE_DROP), rotation=Z_TO_Y, segments=16))
    return m


def arm_base():
    m = Mesh()
    m.extend(cylinder(0.07, 0.04, (0.0, 0.0, 0.02), segments=40))
    return m


def arm_link_1():
    l1 = ARM_L[0]
    m = Mesh()
    m.extend(cylinder(0.04, l1 - 0.04, (0.0, 0.0, 0.04 + (l1 - 0.04) / 2)))
    m.extend(cylinder(0.045, 0.09, (0.0, 0.0, l1), rotation=Z_TO_Y))  # shoulder housing (joint 2 axis)
    return m


def arm_segment(length, section, housing_radius):
    """A link along +x of its frame with a joint housing (about local z) at each end."""
    m = Mesh()
    m.extend(box((length, section, section), (length / 2, 0.0, 0.0)))
    m.extend(cylinder(housing_radius, section + 0.02, (0.0, 0.0, 0.0)))
    m.extend(cylinder(housing_radius * 0.9, section + 0.02, (length, 0.0, 0.0)))
    return m


def arm_link_4():
    l4 = ARM_L[3]
    m = Mesh()
    m.extend(box((l4, 0.05, 0.05), (l4 / 2, 0.0, 0.0)))
    m.extend(cylinder(0.03, 0.07, (0.0, 0.0, 0.0)))
    m.extend(cylinder(0.028, 0.02, (l4, 0.01, 0.0), rotation=Z_TO_Y))  # wrist roll bearing (joint 5 axis)
    return m


def arm_link_5():
    m = Mesh()
    m.extend(cylinder(0.025, 0.09, (0.0, 0.0, 0.045)))
    return m


def tool():
    """Gripper: palm and two fingers, ending at the tool point (the tool frame origin)."""
    m = Mesh()
    m.extend(box((0.03, 0.08, 0.012), (0.0, 0.0, -0.024)))
    for side in (1.0, -1.0):
        m.extend(box((0.02, 0.01, 0.018), (0.0, side * 0.025, -0.009)))
    return m


MESHES = {
    "wheel": wheel,
    "body": body,
    "rocker_left": rocker_left,
    "rocker_right": lambda: rocker_left().mirrored_y(),
    "bogie_left": bogie_left,
    "bogie_right": lambda: bogie_left().mirrored_y(),
    "steer_knuckle": steer_knuckle,
    "arm_base": arm_base,
    "arm_link_1": arm_link_1,
    "arm_link_2": lambda: arm_segment(ARM_L[1], 0.06, 0.04),
    "arm_link_3": lambda: arm_segment(ARM_L[2], 0.05, 0.035),
    "arm_link_4": arm_link_4,
    "arm_link_5": arm_link_5,
    "tool": tool,
}


def fmt(x):
    s = "%.6f" % x
    return "0.000000" if s == "-0.000000" else s


def write_obj(path, name, mesh):
    lines = ["# mobmanip rover mesh '%s', generated by scripts/make_meshes.py; units: m, link frame" % name,
             "o %s" % name]
    lines += ["v %s %s %s" % tuple(fmt(c) for c in v) for v in mesh.vertices]
    lines += ["vn %s %s %s" % tuple(fmt(c) for c in n) for n in mesh.normals]
    lines += ["f " + " ".join("%d//%d" % (v + 1, n + 1) for v, n in face) for face in mesh.faces]
    with open(path, "w", encoding="ascii", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(here), "meshes")
    os.makedirs(out_dir, exist_ok=True)
    for name in sorted(MESHES):
        mesh = MESHES[name]()
        path = os.path.join(out_dir, name + ".obj")
        write_obj(path, name, mesh)
        print("%s: %d vertices, %d triangles" % (path, len(mesh.vertices), len(mesh.faces)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
