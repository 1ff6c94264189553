"""The arm's bindings: DH and URDF-style chains, the paper's arm, FK, Jacobians, IK, closed form, lines.

Expectations are computed here independently: the DH product of Table 1 in numpy, central finite differences
of FK, FK of the IK answers, the reach sphere."""

import math

import numpy as np
import pytest

import mobmanip as mm

# Table 1 of the reference arm (docs/kinematics.md): l1..l5 and the rows (theta offset, d, a, alpha)
L = (0.15, 0.35, 0.30, 0.08, 0.12)
TABLE1 = [(0.0, L[0], 0.0, math.pi / 2), (0.0, 0.0, L[1], 0.0), (0.0, 0.0, L[2], 0.0),
          (0.0, 0.0, L[3], -math.pi / 2), (0.0, L[4], 0.0, 0.0)]
LIMIT = 2.6


def dh_matrix(theta, d, a, alpha):
    """Rz(theta) Tz(d) Tx(a) Rx(alpha) as a 4x4 array."""
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0.0, sa, ca, d],
                     [0.0, 0.0, 0.0, 1.0]])


def table1_fk(q):
    T = np.eye(4)
    for (theta, d, a, alpha), qi in zip(TABLE1, q):
        T = T @ dh_matrix(theta + qi, d, a, alpha)
    return T


def random_configurations(count, seed=1, limit=2.4):
    return np.random.default_rng(seed).uniform(-limit, limit, size=(count, 5))


def models():
    arm = mm.PaperArm()
    return {"PaperArm": arm, "DhChain": arm.chain(), "JointChain": mm.JointChain.from_dh(arm.chain())}


def skew_vector(S):
    return np.array([S[2, 1] - S[1, 2], S[0, 2] - S[2, 0], S[1, 0] - S[0, 1]]) / 2.0


def finite_difference_jacobian(model, q, h=1e-6):
    """Central differences of FK: linear rows from positions, angular rows from dR/dq R^T = [w]x."""
    n = len(q)
    J = np.zeros((6, n))
    R = model.tool_pose(q).rotation
    for i in range(n):
        dq = np.zeros(n)
        dq[i] = h
        plus, minus = model.tool_pose(q + dq), model.tool_pose(q - dq)
        J[:3, i] = (plus.translation - minus.translation) / (2 * h)
        J[3:, i] = skew_vector((plus.rotation - minus.rotation) / (2 * h) @ R.T)
    return J


@pytest.mark.parametrize("name", ["PaperArm", "DhChain", "JointChain"])
def test_fk_equals_the_table1_dh_product(name):
    model = models()[name]
    for q in random_configurations(50):
        np.testing.assert_allclose(model.tool_pose(q).matrix(), table1_fk(q), atol=1e-14)
        np.testing.assert_allclose(model.tool_position(q), table1_fk(q)[:3, 3], atol=1e-14)


def test_dh_chain_frames_are_the_partial_table1_products():
    chain = mm.PaperArm().chain()
    for q in random_configurations(5, seed=9):
        frames = chain.frames(q)
        assert len(frames) == 7
        T = np.eye(4)
        np.testing.assert_allclose(frames[0].matrix(), T, atol=1e-15)
        for i, ((theta, d, a, alpha), qi) in enumerate(zip(TABLE1, q)):
            T = T @ dh_matrix(theta + qi, d, a, alpha)
            np.testing.assert_allclose(frames[i + 1].matrix(), T, atol=1e-12)
        np.testing.assert_allclose(frames[6].matrix(), chain.tool_pose(q).matrix(), atol=1e-15)


def test_the_reference_arm_parameters_and_chain():
    p = mm.PaperArm().parameters
    assert (p.l1, p.l2, p.l3, p.l4, p.l5) == L
    np.testing.assert_array_equal(p.lower, [-LIMIT] * 5)
    np.testing.assert_array_equal(p.upper, [LIMIT] * 5)
    rows = mm.PaperArm().chain().joints
    assert len(rows) == 5
    for row, (theta, d, a, alpha) in zip(rows, TABLE1):
        assert row.type == mm.JointType.Revolute
        assert (row.theta, row.d, row.a) == (theta, d, a)
        assert row.alpha == pytest.approx(alpha, abs=1e-15)
    back = mm.PaperArm.parameters_of(mm.PaperArm().chain())
    assert (back.l1, back.l2, back.l3, back.l4, back.l5) == L
    # a chain outside the family (a theta offset in row 2) has no closed form
    bent = [mm.DhJoint(theta=0.1 if i == 1 else t, d=d, a=a, alpha=al) for i, (t, d, a, al) in enumerate(TABLE1)]
    assert mm.PaperArm.parameters_of(mm.DhChain(bent)) is None


def test_custom_parameters_and_a_dh_chain_with_base_and_tool():
    p = mm.PaperArmParameters()
    p.l2, p.l5 = 0.5, 0.2
    p.lower = [-1.0, -2.0, -np.inf, -2.0, -3.0]
    arm = mm.PaperArm(p)
    np.testing.assert_array_equal(arm.lower_limits, [-1.0, -2.0, -np.inf, -2.0, -3.0])
    rows = [(0.0, 0.15, 0.0, math.pi / 2), (0.0, 0.0, 0.5, 0.0), (0.0, 0.0, 0.30, 0.0), (0.0, 0.0, 0.08, -math.pi / 2),
            (0.0, 0.2, 0.0, 0.0)]
    q = np.array([0.3, -0.4, 0.9, 0.2, -1.0])
    T = np.eye(4)
    for (t, d, a, al), qi in zip(rows, q):
        T = T @ dh_matrix(t + qi, d, a, al)
    np.testing.assert_allclose(arm.tool_pose(q).matrix(), T, atol=1e-14)
    base, tool = dh_matrix(0.4, 0.1, 0.2, 0.3), dh_matrix(-0.2, 0.05, 0.0, 0.7)
    chain = mm.DhChain([mm.DhJoint(d=d, a=a, alpha=al) for (_, d, a, al) in rows], base, tool)
    np.testing.assert_allclose(chain.tool_pose(q).matrix(), base @ T @ tool, atol=1e-14)


def test_a_urdf_style_chain_with_a_prismatic_joint():
    """F_i = F_{i-1} O_i M_i(q_i) in numpy, axes off z, one Fixed joint folded in."""
    def rot(axis, angle):
        axis = np.asarray(axis, float) / np.linalg.norm(axis)
        K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K

    def homogeneous(R, t):
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R, t
        return T

    origins = [homogeneous(rot([1, 0, 0], 0.3), [0.0, 0.0, 0.1]), homogeneous(np.eye(3), [0.2, 0.0, 0.0]),
               homogeneous(rot([0, 1, 0], -0.5), [0.0, 0.1, 0.3]), homogeneous(np.eye(3), [0.0, 0.0, 0.15])]
    axes = [[0, 0, 1], [0, 1, 0], None, [1, 1, 0] / np.sqrt(2)]
    types = [mm.JointType.Revolute, mm.JointType.Revolute, mm.JointType.Fixed, mm.JointType.Prismatic]
    joints = [mm.ChainJoint(t, o, a if a is not None else [0, 0, 1], -2.0, 2.0) for t, o, a in zip(types, origins, axes)]
    tool = homogeneous(np.eye(3), [0.0, 0.0, 0.05])
    chain = mm.JointChain(joints, np.eye(4), tool)
    assert chain.dof == 3
    q = np.array([0.7, -0.3, 0.12])
    T = np.eye(4)
    qi = iter(q)
    for t, o, a in zip(types, origins, axes):
        T = T @ o
        if t == mm.JointType.Revolute:
            T = T @ homogeneous(rot(a, next(qi)), np.zeros(3))
        elif t == mm.JointType.Prismatic:
            T = T @ homogeneous(np.eye(3), next(qi) * np.asarray(a))
    np.testing.assert_allclose(chain.tool_pose(q).matrix(), T @ tool, atol=1e-14)
    np.testing.assert_allclose(chain.jacobian(q), finite_difference_jacobian(chain, q), atol=1e-8)


@pytest.mark.parametrize("name", ["PaperArm", "DhChain", "JointChain"])
def test_jacobians_equal_central_differences_of_fk(name):
    model = models()[name]
    for q in random_configurations(20, seed=2):
        J = model.jacobian(q)
        assert J.shape == (6, 5)
        np.testing.assert_allclose(J, finite_difference_jacobian(model, q), atol=1e-8)
        np.testing.assert_allclose(model.position_jacobian(q), J[:3], atol=0)


@pytest.mark.parametrize("name", ["PaperArm", "DhChain", "JointChain"])
def test_ik_round_trips(name):
    model = models()[name]
    for q in random_configurations(10, seed=3, limit=2.0):
        T = model.tool_pose(q).matrix()
        r = mm.solve_ik(model, T, np.zeros(5))
        assert r.status == mm.IkStatus.Converged and r.ok
        np.testing.assert_allclose(model.tool_pose(r.q).matrix(), T, atol=1e-5)
        assert r.position_error <= 1e-6 and r.orientation_error <= 1e-6
        assert model.within_limits(r.q)
        # the position task takes a position (3,)
        p = T[:3, 3]
        r = mm.solve_ik(model, p, np.zeros(5), task=mm.IkTask.Position)
        assert r.status == mm.IkStatus.Converged
        np.testing.assert_allclose(model.tool_position(r.q), p, atol=1e-6)
        # position and tool axis
        r = mm.solve_ik(model, mm.Frame(T), np.zeros(5), mm.IkTask.PositionAxis)
        assert r.status == mm.IkStatus.Converged
        np.testing.assert_allclose(model.tool_pose(r.q).rotation[:, 2], T[:3, 2], atol=1e-5)


def test_ik_options_and_methods():
    arm = mm.PaperArm()
    q = np.array([0.4, 0.3, -0.8, 0.5, 0.2])
    T = arm.tool_pose(q)
    o = mm.IkOptions()
    o.method = mm.IkMethod.NewtonRaphson
    o.tolerance = 1e-9
    o.task = mm.IkTask.Position
    r = mm.solve_ik(arm, T.translation, q + 0.05, options=o)  # task from the options
    assert r.status == mm.IkStatus.Converged
    assert np.linalg.norm(arm.tool_position(r.q) - T.translation) <= 1e-9
    o.weights = [1, 1, 1, 0, 0, 0]
    np.testing.assert_array_equal(o.weights, [1, 1, 1, 0, 0, 0])
    with pytest.raises(ValueError, match="weights"):
        o.weights = [1, 1, 1]


def test_unreachable_beyond_the_reach_bound():
    for model in models().values():
        direction = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
        p = model.reach_centre() + (model.reach_bound() + 0.05) * direction
        r = mm.solve_ik(model, p, np.zeros(5), task=mm.IkTask.Position)
        assert r.status == mm.IkStatus.Unreachable
        assert str(r.status) == "unreachable"
    arm = mm.PaperArm()
    assert arm.reach_bound() == pytest.approx(L[1] + L[2] + math.hypot(L[3], L[4]), abs=1e-15)
    np.testing.assert_array_equal(arm.reach_centre(), [0, 0, L[0]])


def test_a_non_rotation_target_is_an_invalid_input_status():
    T = np.eye(4)
    T[:3, :3] *= 2.0
    T[:3, 3] = [0.3, 0.1, 0.4]
    r = mm.solve_ik(mm.PaperArm(), T, np.zeros(5))
    assert r.status == mm.IkStatus.InvalidInput
    o = mm.IkOptions()
    o.tolerance = -1.0
    assert mm.solve_ik(mm.PaperArm(), np.eye(4), np.zeros(5), options=o).status == mm.IkStatus.InvalidInput


def test_seeded_ik_round_trips():
    arm = mm.PaperArm()
    for q in random_configurations(10, seed=4, limit=2.0):
        T = arm.tool_pose(q).matrix()
        r = mm.solve_ik_seeded(arm, T, np.zeros(5))
        assert r.status == mm.IkStatus.Converged
        np.testing.assert_allclose(arm.tool_pose(r.q).matrix(), T, atol=1e-5)


def test_closed_form_solutions_each_reproduce_the_target():
    arm = mm.PaperArm()
    for q in random_configurations(20, seed=5, limit=2.0):
        T = arm.tool_pose(q).matrix()
        s = mm.solve_ik_analytic(arm, T)
        assert s.status == mm.AnalyticIkStatus.Ok and s.ok
        assert s.q.shape == (s.count, 5) and 1 <= s.count <= 4 and len(s.branches) == s.count
        for qs in s.q:
            np.testing.assert_allclose(arm.tool_pose(qs).matrix(), T, atol=1e-9)
            assert arm.within_limits(qs)
        # the generating configuration is one of them (up to 2 pi)
        wrapped = np.angle(np.exp(1j * (s.q - q)))
        assert np.min(np.max(np.abs(wrapped), axis=1)) < 1e-8
        # position + pitch: the tool axis' elevation in the vertical plane through the target
        p, a = T[:3, 3], T[:3, 2]
        u = p[:2] / np.linalg.norm(p[:2])
        pitch = math.atan2(a[2], a[:2] @ u)
        s = mm.solve_ik_analytic_position_pitch(arm, p, pitch)
        assert s.ok
        for qs in s.q:
            pose = arm.tool_pose(qs).matrix()
            np.testing.assert_allclose(pose[:3, 3], p, atol=1e-9)
            np.testing.assert_allclose(pose[:3, 2], a, atol=1e-9)


def test_closed_form_unreachable():
    T = np.eye(4)
    T[:3, 3] = [2.0, 0.0, 0.0]
    s = mm.solve_ik_analytic(mm.PaperArm(), T)
    assert s.status == mm.AnalyticIkStatus.Unreachable and s.count == 0 and s.q.shape == (0, 5)
    assert str(s.status) == "unreachable"


def test_straight_line_continuation():
    arm = mm.PaperArm()
    q0 = np.array([0.2, 0.6, -1.2, 0.3, 0.0])
    p0 = arm.tool_position(q0)
    goal = p0 + np.array([0.05, -0.03, 0.04])
    line = mm.plan_cartesian_line(arm, q0, goal)
    assert line.status == mm.CartesianLineStatus.Ok and line.ok
    m = len(line.times)
    assert line.q.shape == (m, 5) and line.qd.shape == (m, 5) and line.actual.shape == (m, 3)
    assert np.all(np.diff(line.times) > 0) and line.times[0] == 0 and line.times[-1] == pytest.approx(line.duration)
    np.testing.assert_allclose(line.q[0], q0, atol=1e-12)
    np.testing.assert_allclose(line.commanded[-1], goal, atol=1e-12)
    # every sample's FK is on the segment, within the reported deviation
    d = goal - p0
    for q, actual in zip(line.q, line.actual):
        pos = arm.tool_position(q)
        np.testing.assert_allclose(pos, actual, atol=1e-12)
        s = np.clip((pos - p0) @ d / (d @ d), 0, 1)
        assert np.linalg.norm(p0 + s * d - pos) <= line.max_deviation + 1e-12
    assert line.max_deviation < 1e-4
    # the joint velocity limits (the arm's own) hold
    assert np.all(np.abs(line.qd) <= arm.parameters.max_velocity * (1 + 1e-9))
    # the DhChain of the same arm plans the same line
    other = mm.plan_cartesian_line(arm.chain(), q0, goal)
    assert other.ok and len(other.times) == m


def test_straight_line_search_and_failure():
    arm = mm.PaperArm()
    q0 = np.array([0.2, 0.6, -1.2, 0.3, 0.0])
    goal = arm.tool_position(q0) + np.array([0.05, 0.0, -0.05])
    line = mm.plan_cartesian_line_search(arm, q0, goal)
    assert line.ok and line.failed_sample == -1
    np.testing.assert_allclose(arm.tool_position(line.q[-1]), goal, atol=1e-6)
    far = mm.plan_cartesian_line_search(arm, q0, [2.0, 0.0, 0.3])
    assert far.status == mm.CartesianLineStatus.IkFailed and far.failed_sample > 0
    assert str(far.status) == "ik_failed"
    # a seed outside the limits is the planner's InvalidInput status
    assert mm.plan_cartesian_line(arm, [3.0, 0, 0, 0, 0], goal).status == mm.CartesianLineStatus.InvalidInput


def test_enums_and_their_text():
    assert str(mm.IkStatus.Converged) == "converged"
    assert str(mm.IkStatus.MaxIterations) == "max_iterations"
    assert str(mm.JointType.Continuous) == "continuous"
    assert str(mm.AnalyticIkStatus.OutOfLimits) == "out_of_limits"
    assert str(mm.CartesianLineStatus.NoPath) == "no_path"
    assert mm.IkStatus.Unreachable.name == "Unreachable"
    assert [t.name for t in mm.IkTask] == ["Position", "PositionAxis", "Pose"]


def test_bad_joint_vectors_raise_naming_the_argument():
    for name, model in models().items():
        with pytest.raises(ValueError, match=r"q: expected shape \(5,\)"):
            model.tool_pose(np.zeros(4))
        with pytest.raises(ValueError, match="q: not finite"):
            model.jacobian([0, 0, np.nan, 0, 0])
        with pytest.raises(ValueError, match="q: not finite"):
            model.tool_pose([0, 0, np.inf, 0, 0])
        with pytest.raises(TypeError, match="q: expected numbers"):
            model.tool_pose(["a", "b", "c", "d", "e"])
        with pytest.raises(ValueError, match="q0"):
            mm.solve_ik(model, np.eye(4), np.zeros(6))
        with pytest.raises(ValueError, match="q0: not finite"):
            mm.solve_ik(model, np.eye(4), [np.nan] * 5)


def test_bad_targets_raise_naming_the_argument():
    arm = mm.PaperArm()
    with pytest.raises(ValueError, match="target: a position"):
        mm.solve_ik(arm, [0.3, 0.0, 0.3], np.zeros(5))  # task Pose
    with pytest.raises(ValueError, match=r"target: expected a Frame.*\(3, 3\)"):
        mm.solve_ik(arm, np.eye(3), np.zeros(5))
    T = np.eye(4)
    T[3, 0] = 1.0
    with pytest.raises(ValueError, match="target: the last row"):
        mm.solve_ik(arm, T, np.zeros(5))
    with pytest.raises(ValueError, match="target: not finite"):
        mm.solve_ik(arm, [np.nan, 0, 0], np.zeros(5), task=mm.IkTask.Position)
    with pytest.raises(TypeError, match="target: expected numbers"):
        mm.solve_ik(arm, "far away", np.zeros(5))
    with pytest.raises(TypeError):
        mm.solve_ik("not a model", np.eye(4), np.zeros(5))


def test_bad_chains_raise_naming_the_argument():
    with pytest.raises(ValueError, match="joints: 0 moving joints"):
        mm.JointChain([])
    with pytest.raises(ValueError, match="joints: 8 moving joints; a chain has 1 to 7"):
        mm.JointChain([mm.ChainJoint() for _ in range(8)])
    assert mm.JointChain([mm.ChainJoint() for _ in range(7)]).dof == 7
    with pytest.raises(ValueError, match=r"joints: joint\[1\].*not a unit vector"):
        mm.JointChain([mm.ChainJoint(), mm.ChainJoint(axis=[0, 0, 2])])
    with pytest.raises(ValueError, match="joints: expected 5 DhJoint rows, got 4"):
        mm.DhChain([mm.DhJoint()] * 4)
    with pytest.raises(ValueError, match=r"DhJoint.a: not finite"):
        mm.DhJoint(a=np.nan)
    rows = [mm.DhJoint() for _ in range(5)]
    rows[2].a = np.nan  # the chain checks its rows again
    with pytest.raises(ValueError, match=r"joints\[2\].a: not finite"):
        mm.DhChain(rows)
    with pytest.raises(ValueError, match="DhJoint: lower limit"):
        mm.DhJoint(lower=1.0, upper=-1.0)
    with pytest.raises(ValueError, match="axis: expected shape"):
        mm.ChainJoint(axis=[0, 1])
    p = mm.PaperArmParameters()
    with pytest.raises(ValueError, match="lower: not finite"):
        p.lower = [0, 0, np.nan, 0, 0]
    with pytest.raises(ValueError, match=r"upper: expected shape \(5,\)"):
        p.upper = [1, 2]
    p.l3 = np.inf
    with pytest.raises(ValueError, match="parameters.l3"):
        mm.PaperArm(p)
    # a 7-joint chain's q has 7 entries
    chain = mm.JointChain([mm.ChainJoint(origin=mm.Frame(np.eye(3), [0.1, 0, 0])) for _ in range(7)])
    with pytest.raises(ValueError, match=r"q: expected shape \(7,\) for a chain of 7 joints, got shape \(5,\)"):
        chain.tool_pose(np.zeros(5))


def test_the_simulator_model_returns_the_bound_types():
    model = mm.Simulator("flat", controller=None).model
    assert isinstance(model.arm, mm.DhChain) and isinstance(model.geometry, mm.RockerBogieGeometry)
    params = model.arm_closed_form
    assert isinstance(params, mm.PaperArmParameters)
    # the closed form of the simulator's arm equals its DH chain
    arm = mm.PaperArm(params)
    for q in random_configurations(5, seed=9, limit=1.0):
        np.testing.assert_allclose(arm.tool_pose(q).matrix(), model.arm.tool_pose(q).matrix(), atol=1e-12)
    assert mm.RockerBogieModel(model.geometry).valid
