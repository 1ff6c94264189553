"""The simulator from Python: Simulator (stepped by you) and run() (a whole run, as rover_sim does it).

Overrides are rover_sim's ``--set KEY=VALUE`` keys, given as keyword arguments; a dot in a key is written
as a double underscore (``physics__dt=0.0005`` is ``--set physics.dt=0.0005``), or pass a dict as
``overrides={"physics.dt": 0.0005}``. ``parameters()`` lists every key.
"""

from __future__ import annotations

import json
from typing import Any, Mapping, Optional

from . import _mobmanip


def _override_dict(overrides: Optional[Mapping[str, Any]], keywords: Mapping[str, Any]) -> dict:
    merged = dict(overrides or {})
    for key, value in keywords.items():
        merged[key.replace("__", ".")] = value
    return merged


class Simulator(_mobmanip.Simulator):
    """A world and a rover in ODE, stepped from Python.

    Args:
        world: a world file, or a name looked up as rover_sim --world does (``"flat"``, ``"stairs.world"``).
        rover: a URDF or a preset name (``"paper"``, ``"osr"``, ``"msl"``) instead of the world's rover.
        seed: seed of the world's random parts (rocks); ``reset(seed)`` changes it.
        dt: physics step, s. duration: the world's run length, s (informational for stepping).
        controller: ``"mission"`` (the world's mission), ``None`` (you call ``set_command``), or an object
            with ``update(state, command)`` / a callable ``f(state) -> RoverCommand | None``.
        overrides: ``--set`` pairs as a dict; keyword arguments add more (``__`` for ``.``).

    Raises:
        FileNotFoundError: no such world. mobmanip.InputError: a bad world file, rover or override
            (the message names FILE:LINE or the key).
    """

    def __init__(self, world: str, rover: Optional[str] = None, seed: Optional[int] = None,
                 dt: Optional[float] = None, duration: Optional[float] = None, controller: Any = "mission",
                 overrides: Optional[Mapping[str, Any]] = None, **keywords: Any) -> None:
        super().__init__(str(world), rover, seed, dt, duration, _override_dict(overrides, keywords), controller)


def run(world: str, rover: Optional[str] = None, seed: Optional[int] = None, dt: Optional[float] = None,
        duration: Optional[float] = None, controller: Any = None, telemetry: Optional[str] = None,
        summary: Optional[str] = None, frames: Optional[str] = None, video: Optional[str] = None,
        fps: float = 30.0, width: int = 640, height: int = 480, camera: str = "chase", progress: bool = False,
        overrides: Optional[Mapping[str, Any]] = None, replay: Optional[str] = None,
        sensors_out: Optional[str] = None, replay_html: Optional[str] = None, **keywords: Any) -> dict:
    """Runs a whole simulation as ``rover_sim`` does and returns its summary (the summary JSON as a dict).

    ``controller=None`` runs the world's mission; a Python controller (see Simulator) replaces it.
    ``telemetry`` / ``summary`` / ``frames`` / ``video`` / ``replay`` (a .glb) / ``sensors_out`` /
    ``replay_html`` (the web page) write the same files as rover_sim's options of those names
    (``--sensors-out``, ``--replay-html``). A world's cameras are drawn.
    """
    text = _mobmanip._run(str(world), rover, seed, dt, duration, _override_dict(overrides, keywords), controller,
                          None if telemetry is None else str(telemetry), None if summary is None else str(summary),
                          None if frames is None else str(frames), None if video is None else str(video),
                          None if replay is None else str(replay), None if sensors_out is None else str(sensors_out),
                          fps, width, height, camera, progress, None if replay_html is None else str(replay_html))
    return json.loads(text)


def parameters() -> list:
    """The ``--set`` parameter schema: one dict per key (key, type, unit, default, min, max, help, ...)."""
    return json.loads(_mobmanip._parameters_json())["parameters"]
