"""The Gymnasium environments of mobmanip (docs/python-envs.md): the API contract, seeding, rewards against
quantities measured independently from the simulator's state, and tasks solved by the scripted baselines."""

import importlib.util
import math
import warnings

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

import mobmanip  # noqa: E402,F401  (registers the environments)
from mobmanip.envs import ENV_IDS  # noqa: E402
from mobmanip.envs import _base  # noqa: E402

from conftest import REPO  # noqa: E402

_spec = importlib.util.spec_from_file_location("baselines", REPO / "examples" / "python" / "baselines.py")
baselines = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(baselines)


def rollout(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    rows = [obs]
    for a in actions:
        obs, reward, terminated, truncated, _ = env.step(a)
        rows.append(np.append(obs, reward))
        if terminated or truncated:
            break
    return rows


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_check_env_passes_without_warnings(env_id):
    env = gym.make(env_id)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped, skip_render_check=True)
    assert [str(w.message) for w in caught] == []
    assert env.spec.max_episode_steps == env.unwrapped.max_episode_steps
    assert env.observation_space.dtype == np.float32 and env.action_space.dtype == np.float32
    assert np.all(np.isfinite(env.observation_space.low)) and np.all(np.isfinite(env.observation_space.high))
    env.close()


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_same_seed_same_trajectory_and_observations_in_their_space(env_id):
    env, other = gym.make(env_id), gym.make(env_id)
    actions = np.random.default_rng(0).uniform(-1, 1, (40,) + env.action_space.shape).astype(np.float32)
    a = rollout(env, 11, actions)
    rollout(env, 12, actions)  # another episode in between
    b = rollout(env, 11, actions)
    c = rollout(other, 11, actions)
    assert len(a) == len(b) == len(c) == 41
    for x, y, z in zip(a, b, c):
        assert np.array_equal(x, y) and np.array_equal(x, z)
        assert env.observation_space.contains(x[:env.observation_space.shape[0]].astype(np.float32))
    assert not np.array_equal(a[0], rollout(env, 12, actions[:0])[0])  # another seed, another goal


def test_rock_layout_follows_the_seed():
    # a fixed camera 8 m above the rock field ahead (the rover out of its view): the same picture for the
    # same seed, another one for another seed
    env = gym.make("mobmanip/DriveRough-v0").unwrapped
    renderer = mobmanip.Renderer(160, 120)

    def picture(seed):
        env.reset(seed=seed)
        return renderer.render(env.sim, eye=[5.0, 0.01, 8.0], target=[5.0, 0.0, 0.0], fov_deg=40).astype(int)

    a = picture(1)
    assert np.array_equal(a, picture(1))
    # 90 rocks of 0.1 m mean diameter over 6.5 m x 13 m cover 0.84 % of the ground: two layouts differ in
    # about 1.7 % of the pixels; more than 0.5 % must change (the same terrain, the same light)
    assert np.abs(a - picture(2)).sum(axis=2).astype(bool).mean() > 0.005
    heights = [env.sim.terrain_height(x, y) for x in np.linspace(2, 7, 6) for y in np.linspace(-3, 3, 6)]
    assert np.ptp(heights) > 0.05  # and the ground under the rocks is not flat


def test_reach_target_is_the_tool_point_of_an_in_limit_configuration():
    # independent check of the sampled target: the simulator's own tool point with the arm at the sampled
    # configuration (arm.q puts it there at spawn) equals the model's DH chain placed by arm_base
    env = gym.make("mobmanip/ReachTarget-v0").unwrapped
    for seed in range(3):
        env.reset(seed=seed)
        q = env.target_q
        assert np.all(q >= env.arm.lower) and np.all(q <= env.arm.upper)
        sim = mobmanip.Simulator("gym_flat.world", controller=None, overrides={"arm.q": list(q)})
        s = sim.state
        np.testing.assert_allclose(env.arm.tool(q), s.rotation.T @ (s.tool - s.position), atol=1e-6)
        st = env.sim.state
        np.testing.assert_allclose(env.target, st.position + st.rotation @ env.arm.tool(q), atol=1e-9)
        assert env.target[2] > 0.08  # above the ground (z = 0)


def test_reach_reward_is_minus_the_measured_distance():
    env = gym.make("mobmanip/ReachTarget-v0").unwrapped
    env.reset(seed=4)
    for _ in range(5):
        _, reward, _, _, info = env.step(np.full(5, 0.5, dtype=np.float32))
        measured = float(np.linalg.norm(env.sim.state.tool - env.target))
        assert reward == pytest.approx(-measured, abs=1e-9) and info["distance"] == pytest.approx(measured)


def test_driving_toward_the_goal_earns_its_progress_and_backing_away_loses_it():
    env = gym.make("mobmanip/DriveRough-v0").unwrapped
    for speed, sign in ((1.0, 1), (-1.0, -1)):
        obs, _ = env.reset(seed=21)
        goal = env.goal[:2].copy()
        start = env.sim.state.position[:2].copy()
        total = 0.0
        for _ in range(150):  # 1.5 s, straight at the goal's bearing (curvature of the circle through it)
            kappa = 2.0 * math.sin(obs[4]) / obs[3] if speed > 0 else 0.0
            obs, reward, terminated, _, _ = env.step(np.array([speed, kappa / _base.MAX_CURVATURE], np.float32))
            total += reward
            assert not terminated
        end = env.sim.state.position[:2]
        progress = np.linalg.norm(goal - start) - np.linalg.norm(goal - end)
        assert sign * progress > 0.2  # it moved 0.2 m or more toward (away from) the goal
        assert total == pytest.approx(_base.PROGRESS_GAIN * progress, rel=1e-6)


def baseline_episode(env_id, seed):
    env = gym.make(env_id)
    success, steps, info = baselines.run_episode(env, baselines.BASELINES[env_id](), seed)
    return env.unwrapped, success, steps, info


def test_reach_baseline_terminates_on_success():
    env, success, steps, info = baseline_episode("mobmanip/ReachTarget-v0", 0)
    assert success and info["outcome"] == "success" and steps < env.max_episode_steps
    assert np.linalg.norm(env.sim.state.tool - env.target) < 0.02


def test_drive_baseline_reaches_the_goal():
    env, success, steps, info = baseline_episode("mobmanip/DriveRough-v0", 0)
    assert success and steps < env.max_episode_steps
    p = env.sim.state.position
    assert math.hypot(p[0] - env.goal[0], p[1] - env.goal[1]) < 0.25


def test_drive_reach_baseline_puts_the_tool_on_the_target():
    env, success, steps, info = baseline_episode("mobmanip/DriveReach-v0", 1)
    assert success and steps < env.max_episode_steps
    assert np.linalg.norm(env.sim.state.tool - env.target) < 0.03
    # the base had to move: the target started 2.5 m or more away, beyond the arm's reach of about 1 m
    assert math.hypot(*(env.sim.state.position[:2] - env.target[:2])) < 1.2


def test_climb_baseline_ends_on_top_of_the_step():
    env, success, _, info = baseline_episode("mobmanip/ClimbStep-v0", 3)
    assert success
    s = env.sim.state
    assert np.all(s.wheel_centre[:, 0] > 1.2) and abs(s.pitch) < math.radians(10)
    # every wheel centre one wheel radius above the top of the step (0.1 m wheels), within 2 cm
    np.testing.assert_allclose(s.wheel_centre[:, 2], env.step_height + 0.1, atol=0.02)


def test_truncation_at_the_step_limit():
    # the registered limit (the TimeLimit wrapper and the environment's own count agree), a shorter one
    # given to gymnasium.make (the wrapper alone), and the environment's own limit without the wrapper
    from mobmanip.envs.reach import ReachTargetEnv

    for env, limit, outcome in ((gym.make("mobmanip/ReachTarget-v0"), 300, "time_limit"),
                                (gym.make("mobmanip/ReachTarget-v0", max_episode_steps=25), 25, "running"),
                                (ReachTargetEnv(max_episode_steps=40), 40, "time_limit")):
        env.reset(seed=1)
        for i in range(1, limit + 1):
            _, _, terminated, truncated, info = env.step(np.zeros(5, np.float32))
            assert not terminated and truncated == (i == limit)
        assert info["outcome"] == outcome and not info["is_success"]


def test_render_gives_rgb_frames():
    env = gym.make("mobmanip/ClimbStep-v0", render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (240, 320, 3) and frame.dtype == np.uint8 and frame.std() > 5
    env.reset(seed=1)  # another step height: a new world, drawn anew
    assert env.render().shape == (240, 320, 3)
    env.close()


def test_async_vector_env_steps_and_seeds_reproducibly():
    envs = gym.vector.AsyncVectorEnv([lambda: gym.make("mobmanip/DriveRough-v0")] * 2)
    try:
        first, _ = envs.reset(seed=5)
        assert first.shape == (2, 17) and first.dtype == np.float32
        assert not np.array_equal(first[0], first[1])  # seeds 5 and 6
        actions = np.tile(np.array([[1.0, 0.2]], np.float32), (2, 1))
        for _ in range(5):
            obs, rewards, terminated, truncated, infos = envs.step(actions)
        assert obs.shape == (2, 17) and rewards.shape == (2,) and not terminated.any()
        assert "distance" in infos and infos["distance"].shape == (2,)
        again, _ = envs.reset(seed=5)
        assert np.array_equal(first, again)
    finally:
        envs.close()


def test_reach_rough_mission_reaches_its_target():
    # worlds/reach_rough.world: DriveReach as a rover_sim mission (drive over the rough ground, then <reach>)
    summary = mobmanip.run("reach_rough.world")
    assert summary["outcome"] == "completed"
    goals = {g["name"]: g for g in summary["goals"]}
    assert goals["across"]["reached"] and goals["target"]["reached"] and goals["target"]["error_m"] < 0.01
