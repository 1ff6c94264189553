"""The batched bindings (fk_batch, jacobian_batch, solve_ik_batch): equal to the single calls in a loop, and
their input checks."""

import time

import numpy as np
import pytest

import mobmanip as mm


def models():
    arm = mm.PaperArm()
    return {"PaperArm": arm, "DhChain": arm.chain(), "JointChain": mm.JointChain.from_dh(arm.chain())}


def configurations(count, seed=1):
    return np.random.default_rng(seed).uniform(-2.6, 2.6, size=(count, 5))


@pytest.mark.parametrize("count", [0, 1, 7, 8, 9, 1023, 1024, 1025, 3001])
def test_paper_arm_fk_batch_equals_the_single_fk(count):
    arm = mm.PaperArm()
    q = configurations(count)
    p, R = mm.fk_batch(arm, q)
    assert p.shape == (count, 3) and R.shape == (count, 3, 3)
    assert p.dtype == np.float64 and R.dtype == np.float64
    for k in range(count):
        T = arm.tool_pose(q[k]).matrix()
        np.testing.assert_allclose(p[k], T[:3, 3], rtol=0, atol=1e-12)
        np.testing.assert_allclose(R[k], T[:3, :3], rtol=0, atol=1e-12)


@pytest.mark.parametrize("name", ["DhChain", "JointChain"])
def test_general_fk_batch_is_bit_identical_to_the_loop(name):
    model = models()[name]
    q = configurations(200, seed=2)
    p, R = mm.fk_batch(model, q)
    for k in range(len(q)):
        f = model.tool_pose(q[k])
        np.testing.assert_array_equal(p[k], f.translation)
        np.testing.assert_array_equal(R[k], f.rotation)


@pytest.mark.parametrize("name", ["PaperArm", "DhChain", "JointChain"])
def test_jacobian_batch_is_bit_identical_to_the_loop(name):
    model = models()[name]
    q = configurations(100, seed=3)
    J = mm.jacobian_batch(model, q)
    assert J.shape == (100, 6, 5)
    for k in range(len(q)):
        np.testing.assert_array_equal(J[k], model.jacobian(q[k]))


@pytest.mark.parametrize("name", ["PaperArm", "DhChain", "JointChain"])
def test_ik_batch_equals_the_loop(name):
    model = models()[name]
    q_true = configurations(20, seed=4) * 0.8
    targets = np.stack([model.tool_pose(q).matrix() for q in q_true])
    targets[3, :3, 3] = [3.0, 0.0, 0.0]  # beyond reach
    q0 = np.zeros(5)
    q, status, iterations = mm.solve_ik_batch(model, targets, q0)
    assert q.shape == (20, 5) and status.shape == (20,) and iterations.shape == (20,)
    assert status.dtype == np.int32
    assert status[3] == mm.IkStatus.Unreachable.value
    for k in range(20):
        r = mm.solve_ik(model, targets[k], q0)
        np.testing.assert_array_equal(q[k], r.q)
        assert status[k] == r.status.value and iterations[k] == r.iterations
    assert np.sum(status == mm.IkStatus.Converged.value) >= 18
    # positions, one seed per target
    seeds = q_true + 0.1
    q, status, _ = mm.solve_ik_batch(model, targets[:, :3, 3], seeds, task=mm.IkTask.Position)
    for k in range(20):
        r = mm.solve_ik(model, targets[k, :3, 3], seeds[k], task=mm.IkTask.Position)
        np.testing.assert_array_equal(q[k], r.q)
        assert status[k] == r.status.value


def test_batch_inputs_in_other_layouts_and_dtypes():
    arm = mm.PaperArm()
    q = configurations(50, seed=5)
    p, R = mm.fk_batch(arm, q)
    wide = np.zeros((50, 10))
    wide[:, ::2] = q
    p2, R2 = mm.fk_batch(arm, wide[:, ::2])  # strided
    np.testing.assert_array_equal(p2, p)
    p3, _ = mm.fk_batch(arm, np.asfortranarray(q))
    np.testing.assert_array_equal(p3, p)
    p4, _ = mm.fk_batch(arm, q.tolist())
    np.testing.assert_array_equal(p4, p)
    q32 = q.astype(np.float32)
    p5, _ = mm.fk_batch(arm, q32)
    np.testing.assert_array_equal(p5, mm.fk_batch(arm, q32.astype(np.float64))[0])
    np.testing.assert_array_equal(mm.fk_batch(arm, np.zeros((4, 5), dtype=int))[0], mm.fk_batch(arm, np.zeros((4, 5)))[0])


def test_bad_batch_inputs_raise_naming_the_argument():
    arm = mm.PaperArm()
    for model in models().values():
        with pytest.raises(ValueError, match=r"q: expected shape \(N, 5\), got shape \(10, 4\)"):
            mm.fk_batch(model, np.zeros((10, 4)))
        with pytest.raises(ValueError, match=r"q: expected shape \(N, 5\), got shape \(5,\)"):
            mm.jacobian_batch(model, np.zeros(5))
    with pytest.raises(TypeError, match="q: expected a float64 array"):
        mm.fk_batch(arm, np.zeros((3, 5), dtype=complex))
    with pytest.raises(TypeError, match="q: expected a float64 array"):
        mm.fk_batch(arm, np.full((3, 5), "x"))
    q = np.zeros((6, 5))
    q[4, 2] = np.nan
    with pytest.raises(ValueError, match=r"q: not finite \(nan at row 4, entry 2\)"):
        mm.fk_batch(arm, q)
    q[4, 2] = np.inf
    with pytest.raises(ValueError, match="q: not finite"):
        mm.jacobian_batch(arm, q)
    targets = np.tile(np.eye(4), (3, 1, 1))
    with pytest.raises(ValueError, match="targets: positions"):
        mm.solve_ik_batch(arm, np.zeros((3, 3)), np.zeros(5))
    with pytest.raises(ValueError, match=r"targets: expected shape \(N, 4, 4\)"):
        mm.solve_ik_batch(arm, np.zeros((3, 3, 3)), np.zeros(5))
    bad = targets.copy()
    bad[1, 3, 0] = 0.5
    with pytest.raises(ValueError, match=r"targets\[1\]: the last row"):
        mm.solve_ik_batch(arm, bad, np.zeros(5))
    with pytest.raises(ValueError, match="q0: 2 seeds for 3 targets"):
        mm.solve_ik_batch(arm, targets, np.zeros((2, 5)))
    with pytest.raises(ValueError, match=r"q0: expected shape \(N, 5\)"):
        mm.solve_ik_batch(arm, targets, np.zeros(4))
    chain7 = mm.JointChain([mm.ChainJoint(origin=mm.Frame(np.eye(3), [0.1, 0, 0])) for _ in range(7)])
    with pytest.raises(ValueError, match=r"q: expected shape \(N, 7\)"):
        mm.fk_batch(chain7, np.zeros((2, 5)))
    assert mm.fk_batch(chain7, np.zeros((2, 7)))[0].shape == (2, 3)
