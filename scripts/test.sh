#!/usr/bin/env bash
# Builds everything with tests (and benchmarks) and runs the whole ctest suite. Non-zero exit on failure.
# Usage: scripts/test.sh [build-dir]      (default: build/test)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/test}"
"$root/scripts/install_deps.sh" --with-kdl
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DMOBMANIP_BUILD_TESTS=ON -DMOBMANIP_BUILD_SIM=ON -DMOBMANIP_BUILD_EXAMPLES=ON -DMOBMANIP_BUILD_BENCHMARKS=ON \
  -DMOBMANIP_WARNINGS_AS_ERRORS=ON
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900
