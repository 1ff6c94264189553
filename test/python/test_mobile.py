"""The mobile base's bindings: wheel inverse and forward models (eqs. 7-10), ICR and Ackermann (eqs. 11-12),
point turns, force-angle stability. Expectations are derived by hand or computed here in numpy."""

import math

import numpy as np
import pytest

import mobmanip as mm

A, C, B, R = 0.40, 0.40, 0.70, 0.1  # the reference platform (Table 2)
# wheel positions in the body frame, Table 2 order (front-left, middle-left, rear-left, rear-right, ...)
WHEELS = np.array([[A, B / 2], [0, B / 2], [-C, B / 2], [-C, -B / 2], [0, -B / 2], [A, -B / 2]])
STEERABLE = [0, 2, 3, 5]


def model():
    return mm.RockerBogieModel(mm.RockerBogieGeometry())


def test_geometry_and_model():
    g = mm.RockerBogieGeometry()
    assert (g.a, g.b, g.c) == (A, B, C)
    np.testing.assert_array_equal(g.wheel_radius, [R] * 6)
    np.testing.assert_array_equal(g.steerable, [True, False, True, True, False, True])
    md = mm.RockerBogieModel(g)
    assert md.valid
    np.testing.assert_array_equal(md.wheel_positions, WHEELS)
    for i in range(6):
        np.testing.assert_array_equal(g.wheel_position(i), WHEELS[i])
    assert md.reach == pytest.approx(math.hypot(A, B / 2))
    # Table 2: alpha_1 = atan(b / 2a), alpha_2 = pi / 2; alpha + beta = pi/2 + gamma (mod 2 pi)
    assert md.table2_alpha(0) == pytest.approx(math.atan(B / (2 * A)))
    assert md.table2_alpha(1) == pytest.approx(math.pi / 2)
    for i in STEERABLE:
        s = md.table2_alpha(i) + md.table2_beta(i, 0.3)
        assert math.cos(s) == pytest.approx(math.cos(math.pi / 2 + 0.3))
        assert math.sin(s) == pytest.approx(math.sin(math.pi / 2 + 0.3))
    with pytest.raises(IndexError, match="index: 6"):
        g.wheel_position(6)
    g.b = -1.0
    assert not mm.RockerBogieModel(g).valid
    assert mm.wheel_commands_from_twist(mm.RockerBogieModel(g), [1, 0, 0]).status == mm.WheelStatus.InvalidInput


def test_straight_drive_by_hand():
    """Driving straight at v: every steering angle 0, every wheel at v / r."""
    c = mm.wheel_commands_from_twist(model(), [0.3, 0.0, 0.0])
    assert c.status == mm.WheelStatus.Ok and c.ok and str(c.status) == "ok"
    np.testing.assert_array_equal(c.steering, np.zeros(6))
    np.testing.assert_allclose(c.rate, np.full(6, 0.3 / R), rtol=1e-15)
    o = mm.twist_from_wheels(model(), np.zeros(6), np.full(6, 0.3 / R))
    np.testing.assert_allclose(o.twist, [0.3, 0, 0], atol=1e-15)
    assert o.slip_rms == pytest.approx(0, abs=1e-15) and o.slip.shape == (6, 2)


def test_inverse_then_forward_is_the_identity():
    rng = np.random.default_rng(7)
    md = model()
    for _ in range(50):
        twist = np.array([rng.uniform(-1, 1), 0.0, rng.uniform(-0.4, 0.4)])
        if abs(twist[0]) < 0.2:
            twist[0] = 0.2
        c = mm.wheel_commands_from_twist(md, twist)
        assert c.ok
        # each wheel's rolling velocity is its contact velocity (rigid body), independently computed
        for i in range(6):
            v = np.array([twist[0] - twist[2] * WHEELS[i, 1], twist[1] + twist[2] * WHEELS[i, 0]])
            u = np.array([math.cos(c.steering[i]), math.sin(c.steering[i])])
            np.testing.assert_allclose(R * c.rate[i] * u, v, atol=1e-12)
        for o in (mm.twist_from_wheels(md, c.steering, c.rate), mm.twist_from_wheels(md, c)):
            np.testing.assert_allclose(o.twist, twist, atol=1e-12)
            assert o.slip_rms < 1e-12


def test_world_twist_is_rotated_into_the_body():
    md = model()
    theta = 0.8
    body = np.array([0.4, 0.0, 0.2])
    Rwb = np.array([[math.cos(theta), -math.sin(theta)], [math.sin(theta), math.cos(theta)]])
    world = np.concatenate([Rwb @ body[:2], body[2:]])
    np.testing.assert_allclose(mm.body_twist_from_world(world, theta), body, atol=1e-15)
    np.testing.assert_allclose(mm.world_twist_from_body(body, theta), world, atol=1e-15)
    a = mm.wheel_commands_from_world_twist(md, world, theta)
    b = mm.wheel_commands_from_twist(md, body)
    np.testing.assert_allclose(a.steering, b.steering, atol=1e-14)
    np.testing.assert_allclose(a.rate, b.rate, atol=1e-14)


def test_sideways_motion_slides_the_middle_wheels():
    c = mm.wheel_commands_from_twist(model(), [0.0, 0.2, 0.0])
    assert c.status == mm.WheelStatus.FixedWheelSlides
    np.testing.assert_array_equal(c.sliding, [False, True, False, False, True, False])
    assert c.sliding_mask == 0b010010


def test_point_turn_by_hand():
    omega = 0.5
    c = mm.point_turn(model(), omega)
    assert c.ok
    front, rear = math.atan(A / (B / 2)), math.atan(C / (B / 2))
    np.testing.assert_allclose(np.abs(c.steering), [front, 0, rear, rear, 0, front], atol=1e-14)
    # the middle wheels: contact velocity vx - omega y = -/+ omega b / 2
    assert c.rate[1] == pytest.approx(-omega * B / 2 / R)
    assert c.rate[4] == pytest.approx(omega * B / 2 / R)
    np.testing.assert_allclose(mm.twist_from_wheels(model(), c).twist, [0, 0, omega], atol=1e-14)


def test_icr_by_hand():
    s = mm.solve_icr([0.0, 0.0, 0.0], [1.0, 1.0])
    assert s.status == mm.IcrStatus.Arc and s.ok and str(s.status) == "arc"
    assert s.curvature == pytest.approx(1.0) and s.radius == pytest.approx(1.0)
    np.testing.assert_allclose(s.centre, [0.0, 1.0], atol=1e-15)
    assert s.turn_angle == pytest.approx(math.pi / 2) and s.arc_length == pytest.approx(math.pi / 2)
    s = mm.solve_icr([1.0, 2.0, 0.0], [3.0, 2.0])
    assert s.status == mm.IcrStatus.Straight and s.curvature == 0 and s.arc_length == pytest.approx(2.0)
    assert math.isnan(s.centre[0])
    assert mm.solve_icr([0, 0, 0], [0, 0]).status == mm.IcrStatus.AtGoal
    assert mm.solve_icr([0, 0, 0], [-1, 0]).status == mm.IcrStatus.BehindOnLine
    o = mm.IcrOptions()
    o.goal_tolerance = -1.0
    assert mm.solve_icr([0, 0, 0], [1, 1], o).status == mm.IcrStatus.InvalidInput


def test_ackermann_axes_pass_through_the_icr():
    rng = np.random.default_rng(11)
    md = model()
    for _ in range(30):
        pose = np.array([rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-math.pi, math.pi)])
        heading = np.array([math.cos(pose[2]), math.sin(pose[2])])
        left = np.array([-heading[1], heading[0]])
        goal = pose[:2] + rng.uniform(2.0, 4.0) * heading + rng.uniform(-1.5, 1.5) * left
        s = mm.solve_icr(pose, goal)
        assert s.status == mm.IcrStatus.Arc
        # the centre is on the heading's perpendicular and equidistant from pose and goal (numpy)
        centre = pose[:2] + s.radius * left
        np.testing.assert_allclose(s.centre, centre, atol=1e-12)
        assert np.linalg.norm(goal - centre) == pytest.approx(abs(s.radius), rel=1e-12)
        c = mm.icr_steering(md, s, 0.3)
        assert c.ok
        icr_body = np.array([0.0, s.radius])
        for i in STEERABLE:
            u = np.array([math.cos(c.steering[i]), math.sin(c.steering[i])])
            # the wheel's axle line (normal to u through the wheel) contains the ICR: (ICR - p_i) . u = 0
            assert (icr_body - WHEELS[i]) @ u == pytest.approx(0.0, abs=1e-12)
            assert abs(c.rate[i]) == pytest.approx(abs(0.3 * s.curvature) * np.linalg.norm(icr_body - WHEELS[i]) / R)
        same = mm.icr_steering(md, s.curvature, 0.3)
        np.testing.assert_array_equal(same.steering, c.steering)
    assert mm.icr_steering(md, mm.solve_icr([0, 0, 0], [0, 0]), 1.0).status == mm.WheelStatus.InvalidInput


def box(half=1.0):
    return np.array([[half, half, 0.0], [-half, half, 0.0], [-half, -half, 0.0], [half, -half, 0.0]])


def test_stability_of_a_box_by_hand():
    """COM at height h over a square of half-side 1: every edge has theta = atan2(1, h), |d| = 1, |f| = m g."""
    m, g, h = 20.0, 9.81, 0.5
    r = mm.force_angle_stability(box(), [0.0, 0.0, h], m)
    assert r.status == mm.StabilityStatus.Ok and r.ok and not r.tipping
    assert len(r.edges) == 4
    for e in r.edges:
        assert e.force_angle == pytest.approx(math.atan2(1.0, h))
        assert e.distance == pytest.approx(1.0)
        assert e.measure == pytest.approx(math.atan2(1.0, h) * m * g)
        assert np.linalg.norm(e.normal) == pytest.approx(math.hypot(1.0, h))
    assert r.min_measure == pytest.approx(math.atan2(1.0, h) * m * g)
    # shifted towards +x by 0.5: the +x edge is the weakest, at distance 0.5
    r = mm.force_angle_stability(box(), [0.5, 0.0, h], m)
    weakest = r.edges[r.weakest_edge]
    np.testing.assert_allclose(weakest.axis, [0, 1, 0], atol=1e-15)
    assert r.min_measure == pytest.approx(math.atan2(0.5, h) * 0.5 * m * g)
    assert r.min_force_angle == pytest.approx(math.atan2(0.5, h))
    # outside the polygon: tipping
    r = mm.force_angle_stability(box(), [1.5, 0.0, h], m)
    assert r.tipping and r.min_force_angle < 0


def test_stability_statuses():
    line = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0.0]])
    assert mm.force_angle_stability(line, [0, 0, 1], 1.0).status == mm.StabilityStatus.DegenerateSupport
    assert mm.force_angle_stability(box(), [0, 0, 1], 0.0).status == mm.StabilityStatus.InvalidInput
    r = mm.force_angle_stability(box(), [0, 0, 1], 1.0, gravity=[0, 0, 0])
    assert r.status == mm.StabilityStatus.ZeroForce and str(r.status) == "zero_force"


def test_bad_mobile_inputs_raise_naming_the_argument():
    md = model()
    with pytest.raises(ValueError, match=r"twist: expected shape \(3,\)"):
        mm.wheel_commands_from_twist(md, [1.0, 0.0])
    with pytest.raises(ValueError, match="twist: not finite"):
        mm.wheel_commands_from_twist(md, [np.nan, 0.0, 0.0])
    with pytest.raises(ValueError, match="theta: not finite"):
        mm.wheel_commands_from_world_twist(md, [1, 0, 0], np.inf)
    with pytest.raises(ValueError, match=r"rate: expected shape \(6,\)"):
        mm.twist_from_wheels(md, np.zeros(6), np.zeros(5))
    with pytest.raises(TypeError, match="steering: expected numbers"):
        mm.twist_from_wheels(md, "abcdef", np.zeros(6))
    with pytest.raises(ValueError, match="goal"):
        mm.solve_icr([0, 0, 0], [1, 2, 3])
    with pytest.raises(ValueError, match=r"contacts: expected shape \(k, 3\), got shape \(4, 2\)"):
        mm.force_angle_stability(np.zeros((4, 2)), [0, 0, 1], 1.0)
    with pytest.raises(ValueError, match="contacts: 17 points, at most 16"):
        mm.force_angle_stability(np.random.default_rng(0).random((17, 3)), [0, 0, 1], 1.0)
    with pytest.raises(ValueError, match="contacts: not finite"):
        mm.force_angle_stability(np.full((4, 3), np.nan), [0, 0, 1], 1.0)
    with pytest.raises(ValueError, match="com"):
        mm.force_angle_stability(box(), [0, 0], 1.0)
    with pytest.raises(ValueError, match="wheel_radius"):
        mm.RockerBogieGeometry().wheel_radius = [0.1] * 5
