#!/usr/bin/env bash
# Builds everything with tests (and benchmarks) and runs the whole ctest suite. Non-zero exit on failure.
# Usage: scripts/test.sh [build-dir]      (default: build/test)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/test}"
mkdir -p "$build" && build="$(cd "$build" && pwd)"  # absolute: ctest runs the venv from elsewhere
"$root/scripts/install_deps.sh" --with-kdl --with-python --with-web --with-xvfb
jobs="$(nproc 2>/dev/null || echo 2)"
# the Python package, built from this tree into a virtual environment of the build folder (docs/python.md)
python="$("$root/scripts/python_env.sh" "$build/venv" "$build/python-build" | tail -n 1)"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DMOBMANIP_BUILD_TESTS=ON -DMOBMANIP_BUILD_SIM=ON -DMOBMANIP_BUILD_EXAMPLES=ON -DMOBMANIP_BUILD_BENCHMARKS=ON \
  -DMOBMANIP_WARNINGS_AS_ERRORS=ON -DMOBMANIP_PYTHON_TEST_INTERPRETER="$python"
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900
