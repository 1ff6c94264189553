"""mobmanip: kinematics of a rocker-bogie mobile manipulator, its ODE simulator and renderer, and
Gymnasium environments (docs/python.md).

The compiled core is mobmanip._mobmanip; everything it defines is available here. Units: m, s, rad.
Importing the package registers the Gymnasium environments (mobmanip/ReachTarget-v0, ...) when Gymnasium is
installed, without importing Gymnasium until one is made.
"""

import os as _os

from . import _mobmanip
from ._mobmanip import *  # noqa: F401,F403
from ._mobmanip import __version__  # noqa: F401
from .simulation import Simulator, run, parameters  # noqa: F401

# the package's own copy of the worlds, rovers and meshes (installed beside this file)
_data = _os.path.join(_os.path.dirname(__file__), "data")
if _os.path.isdir(_data):
    _mobmanip.add_data_directory(_data)

from .envs import register_envs as _register_envs  # noqa: E402

_register_envs()
