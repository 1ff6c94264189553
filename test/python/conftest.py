"""Shared fixtures of the Python package's tests (run by ctest in the interpreter scripts/python_env.sh set up)."""

import os
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def rover_sim():
    """The rover_sim binary of the same build (ctest sets MOBMANIP_ROVER_SIM)."""
    path = os.environ.get("MOBMANIP_ROVER_SIM")
    if not path:
        pytest.skip("MOBMANIP_ROVER_SIM is not set (ctest sets it)")
    return path
