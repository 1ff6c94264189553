"""The arm's joint limits and the tool point in the body frame, read from the rover's URDF.

The environments sample reach targets as the tool point of a random in-limit arm configuration; this is the
forward kinematics of the URDF chain from the body link (``base_link``) to the tool link, joint by joint
(each joint: its fixed origin, then a turn about its axis), with numpy only.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from typing import List, Sequence

import numpy as np


def _rpy_matrix(r: float, p: float, y: float) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _axis_matrix(axis: np.ndarray, angle: float) -> np.ndarray:
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(angle) * k + (1.0 - math.cos(angle)) * (k @ k)


def _numbers(text: str, default: str) -> np.ndarray:
    return np.array([float(v) for v in (text or default).split()])


class ArmChain:
    """The serial chain body -> tool of a rover URDF (the joints named in its ``<mobmanip_rover><arm>``).

    Attributes:
        lower, upper: joint limits of the arm joints, rad (dof,).
        joint_names: the arm joints in order.
    """

    def __init__(self, urdf_path: str, body_link: str = "base_link") -> None:
        root = ET.parse(urdf_path).getroot()
        arm = root.find("mobmanip_rover/arm")
        if arm is None:
            raise ValueError(f"{urdf_path}: no <mobmanip_rover><arm>")
        self.joint_names: List[str] = [j.get("name") for j in arm.findall("joint")]
        tool_link = arm.get("tool")
        by_child = {j.find("child").get("link"): j for j in root.findall("joint")}
        chain = []
        link = tool_link
        while link != body_link:
            joint = by_child.get(link)
            if joint is None:
                raise ValueError(f"{urdf_path}: no joint chain from {body_link} to {tool_link}")
            chain.append(joint)
            link = joint.find("parent").get("link")
        chain.reverse()
        # each element: (origin rotation, origin translation, axis or None for a fixed joint, arm index)
        self._chain = []
        lower, upper = [], []
        for joint in chain:
            origin = joint.find("origin")
            xyz = _numbers(origin.get("xyz") if origin is not None else None, "0 0 0")
            rpy = _numbers(origin.get("rpy") if origin is not None else None, "0 0 0")
            moving = joint.get("type") in ("revolute", "continuous")
            axis = _numbers(joint.find("axis").get("xyz") if joint.find("axis") is not None else None, "1 0 0")
            index = self.joint_names.index(joint.get("name")) if moving else -1
            self._chain.append((_rpy_matrix(*rpy), xyz, axis / np.linalg.norm(axis) if moving else None, index))
        for name in self.joint_names:
            limit = root.find(f"joint[@name='{name}']/limit")
            lower.append(float(limit.get("lower", -math.pi)))
            upper.append(float(limit.get("upper", math.pi)))
        self.lower = np.array(lower)
        self.upper = np.array(upper)

    @property
    def dof(self) -> int:
        return len(self.joint_names)

    def points(self, q: Sequence[float]) -> np.ndarray:
        """The origin of every joint of the chain and the tool point, in the body frame (rows, m)."""
        rotation, translation = np.eye(3), np.zeros(3)
        out = []
        for r0, t0, axis, index in self._chain:
            translation = translation + rotation @ t0
            rotation = rotation @ r0
            if axis is not None:
                rotation = rotation @ _axis_matrix(axis, float(q[index]))
            out.append(translation)
        return np.array(out)

    def tool(self, q: Sequence[float]) -> np.ndarray:
        """The tool point in the body frame, m (3,)."""
        return self.points(q)[-1]
