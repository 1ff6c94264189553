"""mobmanip: kinematics of a rocker-bogie mobile manipulator, its ODE simulator and renderer, and
Gymnasium environments (docs/python.md).

The compiled core is mobmanip._mobmanip; everything it defines is available here. Units: m, s, rad.
Importing the package registers the Gymnasium environments (mobmanip/ReachTarget-v0, ...) when Gymnasium is
installed: at once when Gymnasium is already imported, else as soon as it is (Gymnasium and numpy take
most of an import's time, so the package does not import them itself).
"""

import importlib.abc as _abc
import importlib.util as _util
import os as _os
import sys as _sys

from . import _mobmanip
from ._mobmanip import *  # noqa: F401,F403
from ._mobmanip import __version__  # noqa: F401
from .simulation import Simulator, run, parameters  # noqa: F401
from .sweep import sweep  # noqa: F401

# the package's own copy of the worlds, rovers and meshes (installed beside this file)
_data = _os.path.join(_os.path.dirname(__file__), "data")
if _os.path.isdir(_data):
    _mobmanip.add_data_directory(_data)

from .envs import register_envs as _register_envs  # noqa: E402


class _RegisterWithGymnasium(_abc.MetaPathFinder):
    """Registers the environments right after the first ``import gymnasium``, then leaves sys.meta_path."""

    def find_spec(self, name, path, target=None):
        if name != "gymnasium":
            return None
        _sys.meta_path.remove(self)
        spec = _util.find_spec(name)
        if spec is not None and spec.loader is not None:
            load = spec.loader.exec_module

            def exec_module(module):
                load(module)
                _register_envs()

            spec.loader.exec_module = exec_module
        return spec


if "gymnasium" in _sys.modules:
    _register_envs()
else:
    _sys.meta_path.insert(0, _RegisterWithGymnasium())
