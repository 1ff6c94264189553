#!/usr/bin/env bash
# The main job: set up, build (Release), run the paper's robot through the library, then rover_sim on the
# default world, writing frames, video, telemetry and summary under out/.
# Usage: scripts/demo.sh [rover_sim options...]   (default world: stairs.world)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build/release"
out="$root/out"
"$root/scripts/install_deps.sh" --with-video
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMOBMANIP_BUILD_TESTS=OFF \
  -DMOBMANIP_BUILD_SIM=ON -DMOBMANIP_BUILD_EXAMPLES=ON
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)"
mkdir -p "$out"
echo "== the paper's robot through libmobmanip =="
"$build/examples/paper_robot_demo" | tee "$out/kinematics.txt"
if [ -x "$build/apps/rover_sim/rover_sim" ]; then
  echo "== rover_sim =="
  args=("$@")
  case " $* " in *" --world "*) ;; *) args=(--world stairs.world "${args[@]}") ;; esac
  # 640x480 at 30 fps keeps up with real time on 2 cores (docs/rendering.md); options given to demo.sh
  # come last, so they win
  (cd "$root" && "$build/apps/rover_sim/rover_sim" --width 640 --height 480 --frames "$out/frames" \
     --video "$out/rover.mp4" --telemetry "$out/telemetry.csv" --summary "$out/summary.json" "${args[@]}")
  echo "outputs: $out/summary.json $out/telemetry.csv $out/frames/ $out/rover.mp4 $out/kinematics.txt"
else
  echo "rover_sim was not built; kinematics results: $out/kinematics.txt"
fi
