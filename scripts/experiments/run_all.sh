#!/usr/bin/env bash
# Builds rover_sim and the line_experiment and dead_reckoning examples, then runs every experiment of docs/validation.md:
# sweeps under out/experiments/, plots into docs/img/. The plots need matplotlib and numpy
# (scripts/install_deps.sh --with-plots, or pip install -r scripts/requirements.txt).
#   scripts/experiments/run_all.sh [BUILD_DIR]   (default: build/release, the build of scripts/demo.sh;
#                                                 JOBS=N to limit parallel runs)
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$repo/build/release}"
python3 "$repo/scripts/experiments/common.py"  # fails now, with how to install them, when the plots cannot be made
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMOBMANIP_BUILD_SIM=ON -DMOBMANIP_BUILD_EXAMPLES=ON
fi
cmake --build "$build" -j "${JOBS:-$(nproc)}" --target rover_sim line_experiment dead_reckoning
export ROVER_SIM="$build/apps/rover_sim/rover_sim"
jobs=()
if [ -n "${JOBS:-}" ]; then jobs=(--jobs "$JOBS"); fi
cd "$repo"
for experiment in climbing climbing_presets suspension arm_line kinematics_vs_physics stability stability_presets loads; do
  echo "== $experiment"
  python3 "scripts/experiments/$experiment.py" "${jobs[@]}"
done
echo "== dead_reckoning"
python3 scripts/experiments/dead_reckoning.py "$build/examples/dead_reckoning"
echo "== sweep benchmark"
python3 scripts/experiments/sweep_benchmark.py
