"""mobmanip.Frame: rigid transforms and their 4x4 form."""

import numpy as np
import pytest

import mobmanip


def rotation_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def test_composition_and_inverse_match_4x4_products():
    a = mobmanip.Frame(rotation_z(0.3), [1.0, 2.0, 3.0])
    b = mobmanip.Frame(rotation_z(-1.1) @ rotation_z(0.2).T, [0.5, -0.2, 0.1])
    np.testing.assert_allclose((a * b).matrix(), a.matrix() @ b.matrix(), atol=1e-15)
    np.testing.assert_allclose((a * a.inverse()).matrix(), np.eye(4), atol=1e-15)


def test_a_4x4_array_converts():
    T = np.eye(4)
    T[:3, :3] = rotation_z(0.7)
    T[:3, 3] = [0.1, 0.2, 0.3]
    f = mobmanip.Frame(T)
    np.testing.assert_array_equal(f.translation, [0.1, 0.2, 0.3])
    np.testing.assert_array_equal(f.matrix(), T)


def test_bad_frames():
    bad = np.eye(4)
    bad[3, 0] = 1.0
    with pytest.raises(ValueError, match="last row"):
        mobmanip.Frame(bad)
    with pytest.raises(ValueError, match="translation: not finite"):
        mobmanip.Frame(np.eye(3), [0, np.inf, 0])
    with pytest.raises(TypeError):
        mobmanip.Frame(np.eye(3))
