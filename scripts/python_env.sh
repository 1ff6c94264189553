#!/usr/bin/env bash
# Sets up a virtual environment with the Python package built from this tree (docs/python.md).
# Usage: scripts/python_env.sh VENV [BUILD_DIR]
#   VENV       the virtual environment (created when missing)
#   BUILD_DIR  the package's CMake build folder, kept so that a rebuild is incremental (default: VENV/build)
# Prints the interpreter's path on the last line.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
venv="${1:?usage: scripts/python_env.sh VENV [BUILD_DIR]}"
build="${2:-$venv/build}"
python="${PYTHON:-python3}"
if [ ! -x "$venv/bin/python" ]; then
  "$python" -m venv "$venv"
fi
"$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$root/python/requirements-build.txt"
# no build isolation: the build uses the environment's scikit-build-core and nanobind, and the build folder
# stays between runs
# with node and npm the package carries the replay page's viewer (run(replay_html=...)); npm ci fetches
# the pinned three.js and esbuild
web=()
if command -v node >/dev/null && command -v npm >/dev/null; then
  web=(-Ccmake.define.MOBMANIP_BUILD_WEB_VIEWER=ON)
fi
"$venv/bin/python" -m pip install -q --disable-pip-version-check --no-build-isolation --no-deps \
  -Cbuild-dir="$build" -Ccmake.args=-GNinja "${web[@]}" "$root"
echo "$venv/bin/python"
