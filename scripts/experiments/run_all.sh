#!/usr/bin/env bash
# Builds rover_sim and the line_experiment example, then runs every experiment of docs/validation.md:
# sweeps under out/experiments/, plots into docs/img/.
#   scripts/experiments/run_all.sh [BUILD_DIR]          (default: build; JOBS=N to limit parallel runs)
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$repo/build}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMOBMANIP_BUILD_SIM=ON -DMOBMANIP_BUILD_EXAMPLES=ON
fi
cmake --build "$build" -j "${JOBS:-$(nproc)}" --target rover_sim line_experiment
export ROVER_SIM="$build/apps/rover_sim/rover_sim"
jobs=()
if [ -n "${JOBS:-}" ]; then jobs=(--jobs "$JOBS"); fi
cd "$repo"
for experiment in climbing suspension arm_line kinematics_vs_physics stability; do
  echo "== $experiment"
  python3 "scripts/experiments/$experiment.py" "${jobs[@]}"
done
echo "== sweep benchmark"
python3 scripts/experiments/sweep_benchmark.py
