"""mobmanip/ReachTarget-v0 and mobmanip/DriveReach-v0: putting the tool on a target point
(docs/python-envs.md)."""

from __future__ import annotations

import math
from typing import Tuple

import numpy as np

from ._base import ARM_STEP, PROGRESS_GAIN, DrivingEnv, RoverEnv

REACH_TOLERANCE = 0.02  # m, tool point to target
# the joint ranges the reach targets are sampled from (within the URDF limits of +-2.6 rad): the forward
# half of the workspace, the arm raised rather than folded into the deck
SAMPLE_LOW = np.array([-1.8, -0.3, -2.2, -1.5, -2.6])
SAMPLE_HIGH = np.array([1.8, 1.4, 0.3, 1.5, 2.6])
MIN_CLEARANCE = 0.08  # m: every joint of the sampled configuration and the tool this high above the ground
BODY_MARGIN = 0.1  # m around the body's box (0.7 x 0.44 x 0.16 m, top at z = 0.13) kept free of targets
BODY_BOX = np.array([[-0.35, -0.22, -0.03], [0.35, 0.22, 0.13]])

ARM_ROWS = (
    ("arm_q1", -math.pi, math.pi), ("arm_q2", -math.pi, math.pi), ("arm_q3", -math.pi, math.pi),
    ("arm_q4", -math.pi, math.pi), ("arm_q5", -math.pi, math.pi),
)
TOOL_ROWS = (("tool_body_x", -3.0, 3.0), ("tool_body_y", -3.0, 3.0), ("tool_body_z", -3.0, 3.0))
DIFFERENCE_ROWS = (("target_minus_tool_x", -20.0, 20.0), ("target_minus_tool_y", -20.0, 20.0),
                   ("target_minus_tool_z", -20.0, 20.0))


class ArmTask:
    """The arm half of a task: joint targets moved by increments, the tool and the target observed."""

    reach_tolerance = REACH_TOLERANCE

    def _begin_arm(self, state, target: np.ndarray) -> None:
        self.target = np.array(target, dtype=float)  # world
        self.q_target = np.array(state.arm_q)
        self._lower, self._upper = self.arm.lower, self.arm.upper
        self.distance = math.dist(state.tool, self.target)

    def _move_arm(self, increments: np.ndarray):
        q = self.q_target
        q += ARM_STEP * increments
        np.clip(q, self._lower, self._upper, out=q)
        return q

    def _observe_tool(self, state, out: np.ndarray, i: int) -> None:
        """Rows i..i+2: the tool point in the body frame; i+3..i+5: target minus tool, body frame."""
        p, r = self.position, self.rotation
        tool = self.tool = state.tool
        out[i:i + 3] = (tool - p) @ r
        out[i + 3:i + 6] = (self.target - tool) @ r

    def _evaluate_reach(self, state, reward_of_distance) -> Tuple[float, bool, str]:
        previous = self.distance
        self.distance = math.dist(self.tool, self.target)
        return self._conclude(state, reward_of_distance(previous, self.distance), self.distance < self.reach_tolerance)


class ReachTargetEnv(ArmTask, RoverEnv):
    """The rover stands on flat ground (worlds/gym_flat.world); move the tool onto a seeded reachable target."""

    world = "gym_flat.world"
    OBSERVATION = ARM_ROWS + TOOL_ROWS + (
        ("target_body_x", -3.0, 3.0), ("target_body_y", -3.0, 3.0), ("target_body_z", -3.0, 3.0),
    ) + DIFFERENCE_ROWS
    action_size = 5
    default_max_steps = 300  # 3 s

    def sample_target(self, state) -> np.ndarray:
        """A world point: the tool point of a random in-limit configuration, through the measured body pose."""
        p, r = state.position, state.rotation
        rng = self.np_random
        low, high = np.maximum(SAMPLE_LOW, self.arm.lower), np.minimum(SAMPLE_HIGH, self.arm.upper)
        for _ in range(10000):  # nearly every draw is kept on flat ground
            q = rng.uniform(low, high)
            body = self.arm.points(q)
            world = p + body @ r.T
            ground = np.array([self.sim.terrain_height(x, y) for x, y in world[:, :2]])
            tool = body[-1]
            inside = np.all(tool > BODY_BOX[0] - BODY_MARGIN) and np.all(tool < BODY_BOX[1] + BODY_MARGIN)
            if np.all(world[1:, 2] - ground[1:] > MIN_CLEARANCE) and not inside:
                self.target_q = q
                return world[-1]
        raise RuntimeError("no arm configuration clear of the ground and the body: is the rover upright?")

    def _begin(self, state) -> None:
        self._begin_arm(state, self.sample_target(state))

    def _command(self, action: np.ndarray) -> None:
        self.sim.set_command(arm_q=self._move_arm(action))

    def _observe(self, state, out: np.ndarray) -> None:
        out[0:5] = state.arm_q
        self._observe_tool(state, out, 5)
        out[11:14] = out[8:11]  # target minus tool, then the target itself: target = tool + difference
        out[8:11] = out[5:8] + out[11:14]

    def _evaluate(self, state) -> Tuple[float, bool, str]:
        return self._evaluate_reach(state, lambda previous, now: -now)


TARGET_RANGE = (2.5, 4.0)  # m, horizontal, from the settled body origin
TARGET_BEARING = math.radians(40.0)
TARGET_HEIGHT = (0.2, 0.5)  # m above the terrain under it
REACH_DRIVE_TOLERANCE = 0.03  # m, tool point to target


class DriveReachEnv(ArmTask, DrivingEnv):
    """Drive to and reach a seeded target point over rough terrain (worlds/gym_drive_reach.world)."""

    world = "gym_drive_reach.world"
    OBSERVATION = DrivingEnv.DRIVE_OBSERVATION + TOOL_ROWS + DIFFERENCE_ROWS + ARM_ROWS
    action_size = 7
    default_max_steps = 3000  # 30 s
    reach_tolerance = REACH_DRIVE_TOLERANCE

    def _begin(self, state) -> None:
        rng = self.np_random
        distance = rng.uniform(*TARGET_RANGE)
        bearing = state.yaw + rng.uniform(-TARGET_BEARING, TARGET_BEARING)
        p = state.position
        x, y = p[0] + distance * math.cos(bearing), p[1] + distance * math.sin(bearing)
        self.goal[:] = (x, y, self.sim.terrain_height(x, y) + rng.uniform(*TARGET_HEIGHT))
        self._begin_arm(state, self.goal)

    def _command(self, action: np.ndarray) -> None:
        self.sim.set_command(self._drive_command(action), arm_q=self._move_arm(action[2:]))

    def _observe(self, state, out: np.ndarray) -> None:
        self._observe_drive(state, out)
        self._observe_tool(state, out, 17)
        out[23:28] = state.arm_q

    def _evaluate(self, state) -> Tuple[float, bool, str]:
        return self._evaluate_reach(state, lambda previous, now: PROGRESS_GAIN * (previous - now))
