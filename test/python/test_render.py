"""mobmanip.Renderer: frames of a Simulator as arrays."""

import numpy as np
import pytest

import mobmanip


@pytest.fixture(scope="module")
def renderer():
    return mobmanip.Renderer(160, 120)


def test_frames_are_rgb_arrays_and_repeat_exactly(renderer):
    sim = mobmanip.Simulator("flat", controller=None)
    a = renderer.render(sim)
    assert a.shape == (120, 160, 3) and a.dtype == np.uint8
    assert np.array_equal(a, renderer.render(sim))
    assert a.std() > 10  # not a blank image


def test_the_rover_is_where_the_camera_looks(renderer):
    # a camera straight above the rover sees it in the image centre; moved 5 m aside it sees bare ground
    sim = mobmanip.Simulator("flat", controller=None)
    body = sim.state.position
    above = renderer.render(sim, eye=body + [0.01, 0, 3.0], target=body, fov_deg=30)
    aside = renderer.render(sim, eye=body + [0.01, 5.0, 3.0], target=body + [0, 5.0, 0], fov_deg=30)
    centre = (slice(50, 70), slice(70, 90))
    ground = aside[centre].reshape(-1, 3).astype(float)
    assert ground.std(axis=0).max() < 12  # uniform ground (grid lines aside)
    assert np.abs(above[centre].astype(float).mean(axis=(0, 1)) - ground.mean(axis=0)).max() > 20


def test_a_reset_world_is_uploaded_again(renderer):
    sim = mobmanip.Simulator("rocks", seed=1)
    a = renderer.render(sim, camera="top")
    sim.reset(seed=2)  # other rocks: another picture from the same camera
    b = renderer.render(sim, camera="top")
    assert not np.array_equal(a, b)


def test_bad_arguments(renderer):
    sim = mobmanip.Simulator("flat", controller=None)
    with pytest.raises(ValueError, match="width, height"):
        mobmanip.Renderer(4, 4)
    with pytest.raises(ValueError, match="camera: 'fisheye'"):
        renderer.render(sim, camera="fisheye")
    with pytest.raises(ValueError, match="give both"):
        renderer.render(sim, eye=[1, 1, 1])
    with pytest.raises(ValueError, match="eye: not finite"):
        renderer.render(sim, eye=[np.nan, 0, 1], target=[0, 0, 0])


def test_depth_is_the_distance_along_the_view_axis(renderer):
    # a camera 3 m above flat ground, looking straight down 5 m beside the rover: the ground plane faces the
    # eye, so its distance along the view axis is 3 m at every pixel (the ray lengths grow off-centre)
    sim = mobmanip.Simulator("flat", controller=None)
    spot = sim.state.position * [1, 1, 0] + [0, 5.0, 0]
    rgb, depth = renderer.render_rgbd(sim, eye=spot + [0.001, 0, 3.0], target=spot, fov_deg=40)
    assert depth.shape == (120, 160) and depth.dtype == np.float32 and rgb.shape == (120, 160, 3)
    np.testing.assert_allclose(depth[10:110, 10:150], 3.0, rtol=2e-3)
    # looking at the horizon: the sky is infinitely far, the ground below finite
    _, horizon = renderer.render_rgbd(sim, eye=[0, -5, 0.5], target=[10, -5, 0.5], fov_deg=40)
    assert np.isinf(horizon[0]).all() and np.isfinite(horizon[-1]).all()
    with pytest.raises(ValueError, match="multisampled"):
        mobmanip.Renderer(64, 64, msaa=4).render_rgbd(sim)


def test_a_new_simulator_is_uploaded_even_where_an_old_one_was(renderer):
    # the renderer knows simulators by a number none other has had, not by their address
    a = renderer.render(mobmanip.Simulator("flat", controller=None), camera="top")
    for _ in range(3):  # freed and rebuilt: the same address is likely, the scene must still be new
        b = renderer.render(mobmanip.Simulator("rocks", seed=5), camera="top")
    assert not np.array_equal(a, b)
