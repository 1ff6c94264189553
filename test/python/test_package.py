"""The package itself: its version, its stubs and docstrings, the Gymnasium registration, its data."""

import pathlib
import re
import subprocess
import sys

import mobmanip

REPO = pathlib.Path(__file__).resolve().parents[2]


def test_the_version_is_the_projects():
    cmake = (REPO / "CMakeLists.txt").read_text()
    assert re.search(r"project\(mobmanip VERSION (\S+)", cmake).group(1) == mobmanip.__version__
    assert 'version = "%s"' % mobmanip.__version__ in (REPO / "pyproject.toml").read_text()


def test_type_stubs_and_docstrings_are_installed():
    package = pathlib.Path(mobmanip.__file__).parent
    stub = (package / "_mobmanip.pyi").read_text()
    assert (package / "py.typed").exists()
    for name in ("class Simulator", "class RoverState", "class Renderer", "def drive_command"):
        assert name in stub
    for obj in (mobmanip.Simulator.step, mobmanip.RoverState, mobmanip.Renderer.render, mobmanip.run,
                mobmanip.sweep):
        assert obj.__doc__ and len(obj.__doc__) > 40


def run_python(code):
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout


def test_the_environments_are_registered_whichever_is_imported_first():
    # mobmanip first: Gymnasium is not imported by it, and its import registers the environments
    out = run_python("import sys, mobmanip\nprint('gymnasium' in sys.modules)\nimport gymnasium\n"
                     "print('mobmanip/ReachTarget-v0' in gymnasium.registry)")
    assert out.split() == ["False", "True"]
    out = run_python("import gymnasium, mobmanip\nprint('mobmanip/ReachTarget-v0' in gymnasium.registry)")
    assert out.split() == ["True"]


def test_the_package_carries_its_worlds_and_rovers():
    folders = mobmanip.data_directories()
    assert any(pathlib.Path(f, "worlds", "flat.world").exists() for f in folders)
    assert {"paper", "osr", "msl"} <= set(mobmanip.rover_presets())
    assert pathlib.Path(mobmanip.find_world("stairs")).name == "stairs.world"
