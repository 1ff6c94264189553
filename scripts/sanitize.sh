#!/usr/bin/env bash
# Builds the libraries, the simulator, its loaders and their tests with -fsanitize=address,undefined and
# runs them (all but the timing and packaging tests, which measure or install rather than check memory).
# Usage: scripts/sanitize.sh [build-dir]      (default: build/sanitize)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/sanitize}"
"$root/scripts/install_deps.sh"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMOBMANIP_BUILD_TESTS=ON -DMOBMANIP_BUILD_SIM=ON -DMOBMANIP_BUILD_EXAMPLES=ON \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)"
# leaks inside third-party libraries (assimp on malformed meshes, Mesa) are not the project's: suppressed
# (scripts/lsan.supp)
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
jobs="$(nproc 2>/dev/null || echo 2)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 1800 -E 'packaging|benchmark' -LE render
# the renderer's tests run inside Mesa, whose software rasteriser (llvmpipe) frees some of LLVM's
# allocations with the wrong call and leaks from drivers it unloads (no symbols left to suppress them by):
# memory errors and undefined behaviour are still checked there, leaks and those mismatches are not
ASAN_OPTIONS=detect_leaks=0:alloc_dealloc_mismatch=0:abort_on_error=1 \
  ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 1800 -L render
# and rover_sim itself on every shipped world that runs without an operator
# (a world with sensor cameras draws them inside Mesa: checked as the renderer's tests are)
for world in "$root"/worlds/*.world; do
  [ "$(basename "$world")" = teleop.world ] && continue
  options=detect_leaks=1:abort_on_error=1
  sed -n '/<sensors>/,/<\/sensors>/p' "$world" | grep -q '<camera' &&
    options=detect_leaks=0:alloc_dealloc_mismatch=0:abort_on_error=1
  echo "sanitize: rover_sim --world $(basename "$world") --duration 8"
  ASAN_OPTIONS=$options "$build/apps/rover_sim/rover_sim" --world "$world" --duration 8 --quiet --summary /dev/null
done
