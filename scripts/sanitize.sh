#!/usr/bin/env bash
# Builds the kinematics library tests with -fsanitize=address,undefined and runs them.
# Usage: scripts/sanitize.sh [build-dir]      (default: build/sanitize)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/sanitize}"
"$root/scripts/install_deps.sh"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMOBMANIP_BUILD_TESTS=ON -DMOBMANIP_BUILD_SIM=OFF -DMOBMANIP_BUILD_EXAMPLES=ON \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$build" --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" -E packaging
