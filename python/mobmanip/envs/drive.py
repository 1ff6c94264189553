"""mobmanip/DriveRough-v0 and mobmanip/ClimbStep-v0: driving with (speed, curvature) (docs/python-envs.md)."""

from __future__ import annotations

import math
from typing import Any, Dict, Tuple

import numpy as np

from ._base import PROGRESS_GAIN, DrivingEnv

GOAL_RANGE = (3.0, 6.0)  # m from the rover's settled position
GOAL_BEARING = math.radians(60.0)  # the goal's bearing from the initial heading, within +-this
GOAL_TOLERANCE = 0.25  # m, body origin to goal, horizontal


class DriveRoughEnv(DrivingEnv):
    """Drive to a seeded goal 3-6 m away over a seeded rocky heightfield (worlds/gym_rough.world)."""

    world = "gym_rough.world"
    default_max_steps = 3000  # 30 s

    def _begin(self, state) -> None:
        rng = self.np_random
        distance = rng.uniform(*GOAL_RANGE)
        bearing = state.yaw + rng.uniform(-GOAL_BEARING, GOAL_BEARING)
        p = state.position
        self._set_goal(p[0] + distance * math.cos(bearing), p[1] + distance * math.sin(bearing))
        self.distance = self.goal_distance(p)

    def _evaluate(self, state) -> Tuple[float, bool, str]:
        previous = self.distance
        self.distance = self.goal_distance(self.position)
        return self._conclude(state, PROGRESS_GAIN * (previous - self.distance), self.distance < GOAL_TOLERANCE)


STEP_X = 1.2  # m, the step's face (worlds/gym_step.world)
STEP_HEIGHT = (0.08, 0.20)  # m, seeded per episode
START_YAW_DEG = 8.0  # the rover's initial heading, seeded within +-this
UPRIGHT = math.radians(10.0)  # |roll| and |pitch| within this for a success
PAST_FACE = 0.05  # m: every wheel centre this far past the step's face


class ClimbStepEnv(DrivingEnv):
    """Climb a single step of seeded height ahead (worlds/gym_step.world); the goal point is on the top,
    1.5 m past the face, straight ahead of the start."""

    world = "gym_step.world"
    default_max_steps = 1500  # 15 s

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.step_height = 0.0

    def _episode_overrides(self, rng: np.random.Generator) -> Dict[str, Any]:
        # rounded to 1 mm and 0.1 deg: a simulator is rebuilt for each new pair, reset otherwise
        self.step_height = round(float(rng.uniform(*STEP_HEIGHT)), 3)
        yaw = round(float(rng.uniform(-START_YAW_DEG, START_YAW_DEG)), 1)
        return {"step_height": self.step_height, "rover.yaw_deg": yaw}

    def _remaining(self, state) -> float:
        """How far the rearmost wheel centre still is from the success line, m (0 once past)."""
        return max(0.0, STEP_X + PAST_FACE - float(state.wheel_centre[:, 0].min()))

    def _begin(self, state) -> None:
        self._set_goal(STEP_X + 1.5, 0.0)
        self.distance = self._remaining(state)

    def _evaluate(self, state) -> Tuple[float, bool, str]:
        previous = self.distance
        self.distance = self._remaining(state)
        upright = abs(state.roll) < UPRIGHT and abs(state.pitch) < UPRIGHT
        return self._conclude(state, PROGRESS_GAIN * (previous - self.distance), self.distance == 0.0 and upright)
