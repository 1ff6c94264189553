#!/usr/bin/env python3
"""Scripted baselines of the mobmanip Gymnasium environments (docs/python-envs.md): no learning, one
controller per environment, each run for N seeded episodes; prints one line per environment with its
success rate and mean episode length.

    python examples/python/baselines.py [--episodes N] [--env ID ...] [--speed]

``--speed`` also measures DriveRough's env steps per second (2000 steps of a constant action, 10 physics
steps each) against the same commands stepped without the environment.

- ReachTarget: the arm IK of the target through the measured body pose (mobmanip.arm_ik_world), then the
  joint targets servoed to it at the largest increment.
- DriveRough: heading pursuit: the circle through the goal tangent to the heading (curvature 2 sin(e) / d),
  full speed, slower while the goal is far off the heading.
- ClimbStep: straight ahead at full speed.
- DriveReach: pursuit to a stand-off point short of the target, then as ReachTarget, re-solving the IK every
  step through the body pose measured on the rough ground.
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import gymnasium as gym
import numpy as np

import mobmanip
from mobmanip.envs import ENV_IDS
from mobmanip.envs._base import ARM_STEP, MAX_CURVATURE, MAX_SPEED


def pursuit(heading_error: float, distance: float) -> np.ndarray:
    """(speed, curvature) actions toward a point at `distance` m and `heading_error` rad off the heading."""
    curvature = 2.0 * math.sin(heading_error) / max(distance, 1e-3)
    speed = 1.0 if abs(heading_error) < 0.6 else 0.5
    return np.array([speed, np.clip(curvature / MAX_CURVATURE, -1.0, 1.0)])


class ArmServo:
    """Joint targets toward the IK solution of the env's target, re-solved from the measured state."""

    def __init__(self) -> None:
        self.q = None

    def increments(self, env) -> np.ndarray:
        state = env.sim.state
        seed = state.arm_q if self.q is None else self.q
        q, converged = mobmanip.arm_ik_world(env.model, state, env.target, seed)
        if converged or self.q is None:
            self.q = q
        return np.clip((self.q - env.q_target) / ARM_STEP, -1.0, 1.0)


class ReachBaseline:
    def __init__(self) -> None:
        self.servo = ArmServo()

    def __call__(self, env, obs: np.ndarray) -> np.ndarray:
        return self.servo.increments(env)


class DriveBaseline:
    def __call__(self, env, obs: np.ndarray) -> np.ndarray:
        return pursuit(obs[4], obs[3])


class StepBaseline:
    def __call__(self, env, obs: np.ndarray) -> np.ndarray:
        return np.array([1.0, 0.0])


class DriveReachBaseline:
    STANDOFF = 0.75  # m, body origin to target, horizontal: the arm reaches it from there

    def __init__(self) -> None:
        self.servo = ArmServo()
        self.parked = False

    def __call__(self, env, obs: np.ndarray) -> np.ndarray:
        action = np.zeros(7)
        if not self.parked:
            self.parked = obs[3] < self.STANDOFF
        if not self.parked:
            action[:2] = pursuit(obs[4], obs[3])
            return action
        action[2:] = self.servo.increments(env)
        return action


BASELINES = {
    "mobmanip/ReachTarget-v0": ReachBaseline,
    "mobmanip/DriveRough-v0": DriveBaseline,
    "mobmanip/ClimbStep-v0": StepBaseline,
    "mobmanip/DriveReach-v0": DriveReachBaseline,
}


def run_episode(env, policy, seed: int):
    """One episode under `policy`; returns (success, steps, the last info)."""
    obs, info = env.reset(seed=seed)
    steps = 0
    while True:
        obs, _, terminated, truncated, info = env.step(policy(env.unwrapped, obs).astype(np.float32))
        steps += 1
        if terminated or truncated:
            return bool(info["is_success"]), steps, info


def measure_speed(steps: int = 2000) -> None:
    env = gym.make("mobmanip/DriveRough-v0")
    sim_env = env.unwrapped
    action = np.array([0.6, 0.1], np.float32)
    env.reset(seed=0)
    wall, cpu = time.perf_counter(), time.process_time()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    sim_env.reset(seed=0)
    sim = sim_env.sim
    command = mobmanip.drive_command(sim_env.model, 0.6 * MAX_SPEED, 0.1 * MAX_CURVATURE)
    bare_wall, bare_cpu = time.perf_counter(), time.process_time()
    for _ in range(steps):
        sim.set_command(command)
        sim.step(sim_env.frame_skip)
    bare_wall, bare_cpu = time.perf_counter() - bare_wall, time.process_time() - bare_cpu
    print(f"mobmanip/DriveRough-v0 speed: {steps / wall:.0f} env steps/s wall, {steps / cpu:.0f} by CPU time; "
          f"the physics alone {steps / bare_wall:.0f} wall, {steps / bare_cpu:.0f} by CPU time", flush=True)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=10, help="seeded episodes per environment (seeds 0..N-1)")
    parser.add_argument("--env", nargs="*", default=list(ENV_IDS), choices=list(ENV_IDS))
    parser.add_argument("--speed", action="store_true", help="also measure DriveRough's env steps per second")
    args = parser.parse_args(argv)
    if args.speed:
        measure_speed()
    for env_id in args.env:
        env = gym.make(env_id)
        start = time.perf_counter()
        results = [run_episode(env, BASELINES[env_id](), seed) for seed in range(args.episodes)]
        env.close()
        successes = sum(r[0] for r in results)
        outcomes = {}
        for r in results:
            outcomes[r[2]["outcome"]] = outcomes.get(r[2]["outcome"], 0) + 1
        print(f"{env_id}: success {successes}/{args.episodes} ({100.0 * successes / args.episodes:.0f} %), "
              f"mean episode length {np.mean([r[1] for r in results]):.1f} steps, outcomes "
              f"{dict(sorted(outcomes.items()))}, {time.perf_counter() - start:.1f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
