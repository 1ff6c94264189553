"""What the mobmanip environments share: the simulator's life cycle, seeding, stepping, the tip-over check,
rendering and the drive action (docs/python-envs.md)."""

from __future__ import annotations

import math
from typing import Any, Dict, Optional, Sequence, Tuple

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .. import _mobmanip
from ..simulation import Simulator
from ._arm import ArmChain

MAX_SPEED = 0.5  # m/s at action +-1
MAX_CURVATURE = 1.0  # 1/m at action +-1 (a 1 m turning circle: the corner wheels steer 0.6 rad at most)
ARM_STEP = 0.02  # rad: change of an arm joint's target per action at +-1 (2 rad/s at 100 Hz)
TIP_ANGLE = math.radians(45.0)  # |roll| or |pitch| beyond this ends an episode as tipped over
STEERED = np.array([0, 2, 3, 5])  # the steered wheels 1, 3, 4, 6
SUCCESS_BONUS = 10.0
TIP_PENALTY = 10.0
PROGRESS_GAIN = 10.0  # reward per metre of progress


def wrap_angle(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def box(rows: Sequence[Tuple[str, float, float]]) -> spaces.Box:
    """A float32 Box from (name, low, high) rows: the documented observation layout."""
    return spaces.Box(np.array([r[1] for r in rows], dtype=np.float32),
                      np.array([r[2] for r in rows], dtype=np.float32), dtype=np.float32)


class RoverEnv(gym.Env):
    """A mobmanip world with the rover commanded from the actions (``controller=None``).

    Subclasses set ``world``, ``OBSERVATION`` (the rows of the observation), ``action_size``, and define
    ``_begin(state)`` (the episode's goal, after the rover has settled), ``_command(action)``,
    ``_observe(state, out)`` and ``_evaluate(state) -> (reward, terminated, outcome)``; they may vary the world
    per episode with ``_episode_overrides(rng)``.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 25}
    world = ""
    OBSERVATION: Sequence[Tuple[str, float, float]] = ()
    action_size = 2
    frame_skip = 10  # physics steps (1 ms) per action: 100 Hz control
    settle_steps = 500  # physics steps at reset with the actuators still, for the rover to come to rest
    default_max_steps = 1000

    def __init__(self, render_mode: Optional[str] = None, width: int = 320, height: int = 240,
                 max_episode_steps: Optional[int] = None) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: {render_mode!r} is not one of {self.metadata['render_modes']}")
        self.render_mode = render_mode
        self.width, self.height = int(width), int(height)
        self.max_episode_steps = int(max_episode_steps or self.default_max_steps)
        self.observation_space = box(self.OBSERVATION)
        self.action_space = spaces.Box(-1.0, 1.0, (self.action_size,), dtype=np.float32)
        self._low = self.observation_space.low
        self._high = self.observation_space.high
        self._obs = np.zeros(len(self.OBSERVATION), dtype=np.float32)
        self._action = np.zeros(self.action_size)
        self.sim: Optional[Simulator] = None
        self.model = None
        self.arm: Optional[ArmChain] = None
        self._overrides: Optional[Dict[str, Any]] = None
        self._renderer = None
        self.elapsed = 0
        self.position, self.rotation = np.zeros(3), np.eye(3)  # the body pose of the last observation
        self.distance = 0.0
        self.outcome = "running"

    # --- the episode ---------------------------------------------------------------------------------
    def _episode_overrides(self, rng: np.random.Generator) -> Dict[str, Any]:
        return {}

    def _make_world(self, rng: np.random.Generator) -> None:
        world_seed = int(rng.integers(0, 2**31 - 1))
        overrides = self._episode_overrides(rng)
        if self.sim is None or overrides != self._overrides:
            self.sim = Simulator(self.world, seed=world_seed, controller=None, overrides=overrides)
            self._overrides = overrides
            self.model = self.sim.model  # a copy: read once per simulator, not per step
            if self.arm is None and self.model.arm_dof > 0:
                self.arm = ArmChain(self.model)
        else:
            self.sim.reset(seed=world_seed)

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        self._make_world(self.np_random)
        self.sim.step(self.settle_steps)
        state = self.sim.state
        self.elapsed = 0
        self.outcome = "running"
        self._begin(state)
        return self._observation(state), self._info()

    def step(self, action):
        a = self._action
        a[:] = action
        np.minimum(np.maximum(a, -1.0, out=a), 1.0, out=a)  # the ufuncs: a third of np.clip's cost
        self._command(a)
        self.sim.step(self.frame_skip)
        self.elapsed += 1
        state = self.sim.state
        obs = self._observation(state)
        if not self.sim.finite():
            reward, terminated, self.outcome = -TIP_PENALTY, True, "diverged"
        else:
            reward, terminated, self.outcome = self._evaluate(state)
        truncated = not terminated and self.elapsed >= self.max_episode_steps
        if truncated:
            self.outcome = "time_limit"
        return obs, float(reward), terminated, truncated, self._info()

    def _observation(self, state) -> np.ndarray:
        # the body pose, read once per step (each read of a state array makes a new numpy array)
        self.position, self.rotation = state.position, state.rotation
        self._observe(state, self._obs)
        np.minimum(np.maximum(self._obs, self._low, out=self._obs), self._high, out=self._obs)
        return self._obs.copy()  # the caller may keep it: the buffer is reused next step

    def _info(self) -> Dict[str, Any]:
        return {"distance": self.distance, "is_success": self.outcome == "success", "outcome": self.outcome}

    def _conclude(self, state, reward: float, success: bool) -> Tuple[float, bool, str]:
        """(reward, terminated, outcome) of a step: tipping over first, then success, else running."""
        if self.tipped(state):
            return reward - TIP_PENALTY, True, "tipped_over"
        if success:
            return reward + SUCCESS_BONUS, True, "success"
        return reward, False, "running"

    def tipped(self, state) -> bool:
        """|roll| or |pitch| beyond TIP_ANGLE, or upside down."""
        return abs(state.roll) > TIP_ANGLE or abs(state.pitch) > TIP_ANGLE or self.rotation[2, 2] < 0.0

    # --- rendering -----------------------------------------------------------------------------------
    def render(self):
        if self.render_mode != "rgb_array" or self.sim is None:
            return None
        if self._renderer is None:
            self._renderer = _mobmanip.Renderer(self.width, self.height)
        return self._renderer.render(self.sim, camera="chase")

    def close(self) -> None:
        self._renderer = None
        super().close()

    # --- hooks ---------------------------------------------------------------------------------------
    def _begin(self, state) -> None:
        raise NotImplementedError

    def _command(self, action: np.ndarray) -> None:
        raise NotImplementedError

    def _observe(self, state, out: np.ndarray) -> None:
        raise NotImplementedError

    def _evaluate(self, state) -> Tuple[float, bool, str]:
        raise NotImplementedError


class DrivingEnv(RoverEnv):
    """Driving toward a goal point on the ground: the (speed, curvature) action and the driving observation.

    Observation rows 0..16 (DRIVE_OBSERVATION); ``goal`` is (x, y) in the world.
    """

    DRIVE_OBSERVATION = (
        ("goal_body_x", -20.0, 20.0), ("goal_body_y", -20.0, 20.0), ("goal_body_z", -20.0, 20.0),
        ("goal_distance", 0.0, 30.0), ("heading_error", -math.pi, math.pi),
        ("roll", -math.pi, math.pi), ("pitch", -math.pi / 2, math.pi / 2),
        ("velocity_body_x", -5.0, 5.0), ("velocity_body_y", -5.0, 5.0), ("velocity_body_z", -5.0, 5.0),
        ("angular_velocity_body_x", -10.0, 10.0), ("angular_velocity_body_y", -10.0, 10.0),
        ("angular_velocity_body_z", -10.0, 10.0),
        ("steer_1", -1.5, 1.5), ("steer_3", -1.5, 1.5), ("steer_4", -1.5, 1.5), ("steer_6", -1.5, 1.5),
    )
    OBSERVATION = DRIVE_OBSERVATION

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.goal = np.zeros(3)  # world; z: the terrain under it

    def _drive_command(self, action: np.ndarray):
        """The wheel command of action[0] (speed) and action[1] (curvature), through the ICR steering."""
        return _mobmanip.drive_command(self.model, action[0] * MAX_SPEED, action[1] * MAX_CURVATURE)

    def _command(self, action: np.ndarray) -> None:
        self.sim.set_command(self._drive_command(action))

    def _set_goal(self, x: float, y: float) -> None:
        self.goal[:] = (x, y, self.sim.terrain_height(x, y))

    def goal_distance(self, position: np.ndarray) -> float:
        return math.hypot(self.goal[0] - position[0], self.goal[1] - position[1])

    def _observe_drive(self, state, out: np.ndarray) -> None:
        p, r, g = self.position, self.rotation, self.goal
        out[0:3] = (g - p) @ r
        dx, dy = g[0] - p[0], g[1] - p[1]
        out[3] = math.hypot(dx, dy)
        out[4] = wrap_angle(math.atan2(dy, dx) - state.yaw)
        out[5] = state.roll
        out[6] = state.pitch
        out[7:10] = state.linear_velocity @ r
        out[10:13] = state.angular_velocity @ r
        out[13:17] = state.steer[STEERED]

    def _observe(self, state, out: np.ndarray) -> None:
        self._observe_drive(state, out)
