#!/usr/bin/env bash
# Builds one libFuzzer harness of test/fuzz/ (clang, -fsanitize=fuzzer,address,undefined) and runs it for
# a while with its seeds and dictionary (docs/fuzzing.md).
#
# Usage: scripts/fuzz.sh TARGET SECONDS [BUILD_DIR]
#   TARGET     world | urdf | urdf_values | mesh | set
#   SECONDS    fuzzing time (libFuzzer -max_total_time); 0 only builds the harness
#   BUILD_DIR  the clang build (default: build/fuzz); configured on first use
#
# Kept in BUILD_DIR, outside the tracked files:
#   corpus/TARGET/     the working corpus, grown from run to run
#   seeds/TARGET/      the project's files the run starts from (made afresh each run)
#   findings/TARGET/   crash-*, timeout-*, leak-*, oom-* inputs and one log per run (fuzz-DATE.log)
# Environment: CXX (default clang++), JOBS (build jobs, default: all cores), FUZZ_FLAGS (more libFuzzer
# flags, e.g. "-jobs=2 -workers=2"). Exit status: 0 when the run found nothing, 1 when it did, 2 for a bad
# command line.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"

usage() { echo "usage: scripts/fuzz.sh world|urdf|urdf_values|mesh|set SECONDS [BUILD_DIR]" >&2; exit 2; }
[ $# -ge 2 ] && [ $# -le 3 ] || usage
target="$1"
seconds="$2"
build="${3:-$root/build/fuzz}"
case "$target" in world|urdf|urdf_values|mesh|set) ;; *) usage ;; esac
case "$seconds" in ''|*[!0-9]*) usage ;; esac
build="$(mkdir -p "$build" && cd "$build" && pwd)"

# ---- build ---------------------------------------------------------------------------------------------
if [ ! -f "$build/CMakeCache.txt" ]; then
  generator=()
  command -v ninja > /dev/null 2>&1 && generator=(-G Ninja)
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_CXX_COMPILER="${CXX:-clang++}" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DMOBMANIP_BUILD_TESTS=ON -DMOBMANIP_BUILD_SIM=ON -DMOBMANIP_BUILD_FUZZERS=ON \
    -DMOBMANIP_BUILD_EXAMPLES=OFF -DMOBMANIP_BUILD_BENCHMARKS=OFF
fi
cmake --build "$build" --target "fuzz_$target" -j "${JOBS:-$(nproc 2>/dev/null || echo 2)}"
fuzzer="$build/test/fuzz/fuzz_$target"
if [ "$seconds" -eq 0 ]; then
  echo "built $fuzzer" >&2
  exit 0
fi

# ---- seeds: the project's own files (and one --set argument per file) -----------------------------------
seeds="$build/seeds/$target"
corpus="$build/corpus/$target"
findings="$build/findings/$target"
rm -rf "$seeds"
mkdir -p "$seeds" "$corpus" "$findings"
case "$target" in
  world) cp "$root"/worlds/*.world "$seeds"/ ;;
  urdf) cp "$root"/urdf/*.urdf "$seeds"/ ;;
  urdf_values) ;;  # its regression corpus: edits of urdf/rover.urdf
  mesh) cp "$root"/meshes/*.ply "$root"/test/fuzz/regression/mesh/*.obj "$seeds"/ ;;
  set) n=0
       while IFS= read -r line || [ -n "$line" ]; do
         [ -n "$line" ] && printf '%s\n' "$line" > "$seeds/line_$((n += 1))"
       done < "$root/test/fuzz/regression/set/every_key.txt" ;;
esac

# ---- run ------------------------------------------------------------------------------------------------
log="$findings/fuzz-$(date +%Y%m%d-%H%M%S).log"
echo "fuzz_$target for $seconds s: corpus $corpus, findings and log in $findings/" >&2
export LSAN_OPTIONS="suppressions=$root/test/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
before="$(ls "$findings" | grep -cv '\.log$' || true)"
status=0
# shellcheck disable=SC2086  # FUZZ_FLAGS is a list of flags
"$fuzzer" -dict="$root/test/fuzz/$target.dict" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$findings/" ${FUZZ_FLAGS:-} \
  "$corpus" "$seeds" "$root/test/fuzz/regression/$target" 2>&1 | tee "$log" || status=$?
after="$(ls "$findings" | grep -cv '\.log$' || true)"
echo "corpus: $(find "$corpus" -type f | wc -l) inputs, $(du -sh "$corpus" | cut -f1); log: $log" >&2
if [ "$status" -ne 0 ] || [ "$after" -gt "$before" ]; then
  echo "FINDINGS in $findings/ (new: $((after - before))); reproduce with $fuzzer FILE" >&2
  exit 1
fi
echo "no findings" >&2
