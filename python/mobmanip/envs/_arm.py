"""The arm as the environments use it: its joint limits and its points in the body frame, from the rover
model's own DH chain (``RoverModel.arm``, Table 1 read from the URDF) placed by ``RoverModel.arm_base``."""

from __future__ import annotations

from typing import Sequence

import numpy as np


class ArmChain:
    """The rover's arm in the body frame.

    Attributes:
        lower, upper: joint limits of the arm joints, rad (dof,).
    """

    def __init__(self, model) -> None:
        if model.arm is None:
            raise ValueError(f"{model.urdf_path}: the rover has no 5-joint arm")
        self._chain = model.arm
        base = model.arm_base
        self._base_rotation, self._base_translation = base.rotation, base.translation
        self.lower = np.asarray(self._chain.lower_limits)
        self.upper = np.asarray(self._chain.upper_limits)

    @property
    def dof(self) -> int:
        return int(self._chain.dof)

    def points(self, q: Sequence[float]) -> np.ndarray:
        """The origins of the DH frames 0..5 and the tool point, in the body frame (rows, m)."""
        origins = np.array([f.translation for f in self._chain.frames(q)])
        return origins @ self._base_rotation.T + self._base_translation

    def tool(self, q: Sequence[float]) -> np.ndarray:
        """The tool point in the body frame, m (3,)."""
        return self.points(q)[-1]
