#!/usr/bin/env bash
# Mutation check: plants each bug of a mutation list, one at a time, and runs the tests that must catch it.
#
#   scripts/mutation_check.sh BUILD_DIR [MUTATIONS_FILE] [--only TEXT]
#
# BUILD_DIR is the script's own: it holds a scratch copy of the source tree (BUILD_DIR/src, the working
# tree's tracked and untracked files, kept in sync) and its build (BUILD_DIR/build, Release, tests on).
# The mutations are applied to the scratch copy only, so the working tree is never modified; the mutated
# scratch file is restored after each mutation, also on failure or Ctrl-C (trap).
#
# MUTATIONS_FILE (default scripts/mutations.txt): one mutation per line, five fields separated by " ||| ":
#
#   FILE ||| ORIGINAL ||| REPLACEMENT ||| CTEST_REGEX ||| TARGETS
#
# FILE is relative to the repository root; ORIGINAL must occur exactly once in it and is replaced by
# REPLACEMENT (literal text, "\n" stands for a line break, REPLACEMENT may be empty); CTEST_REGEX selects
# the tests that must fail (ctest -R); TARGETS are the build targets of those tests (space-separated).
# Blank lines and lines starting with '#' are ignored; the comment line just above a mutation names it.
# --only TEXT runs the mutations whose name or file contains TEXT.
#
# Before any mutation the listed tests must build and pass unmutated (else exit 2). Each mutation is then
# killed (its tests fail), survived (they pass: a hole in the suite), or invalid (it does not compile,
# ORIGINAL is not found exactly once). Exit status: 0 when every mutation was killed, 1 when one
# survived, else 2 when one was invalid or the setup failed (a regex that selects no test, say).
# MUTATION_JOBS (default 1) is the build parallelism; builds and tests run under `nice -n 10`.
set -euo pipefail

usage() {
  sed -n '2,4p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
}

[[ $# -ge 1 ]] || usage
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="$(mkdir -p "$1" && cd "$1" && pwd)"
shift
list="$root/scripts/mutations.txt"
only=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --only) only="${2:?--only needs a text}"; shift 2 ;;
    -h | --help) usage ;;
    *) list="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; shift ;;
  esac
done
[[ -f "$list" ]] || { echo "mutation_check: no mutation list $list" >&2; exit 2; }
case "$work/" in
  "$root/src/"* | "$root/include/"* | "$root/test/"*) echo "mutation_check: BUILD_DIR must not be inside the sources" >&2; exit 2 ;;
esac
scratch="$work/src"
build="$work/build"
logs="$work/logs"
jobs="${MUTATION_JOBS:-1}"
mkdir -p "$scratch" "$build" "$logs"

# ---- restore the mutated scratch file whatever happens ------------------------------------------------
pending=""  # scratch path of the file currently mutated
backup="$work/original.bak"
restore() {
  if [[ -n "$pending" ]]; then
    cp "$backup" "$pending"  # a fresh mtime, so the next build recompiles it
    pending=""
  fi
}
trap 'restore' EXIT
trap 'restore; echo "mutation_check: interrupted, $scratch restored" >&2; exit 130' INT TERM

# ---- scratch copy of the working tree ----------------------------------------------------------------
# only files whose content differs are copied (unchanged files keep their mtime: incremental builds)
sync_scratch() {
  local f
  (cd "$root" && git ls-files -z -c -o --exclude-standard) | while IFS= read -r -d '' f; do
    [[ -f "$root/$f" ]] || continue  # deleted in the working tree
    if ! cmp -s "$root/$f" "$scratch/$f"; then
      mkdir -p "$(dirname "$scratch/$f")"
      cp "$root/$f" "$scratch/$f"
    fi
  done
}

# ---- the mutation list --------------------------------------------------------------------------------
names=() files=() originals=() replacements=() regexes=() targets=() lines=()
parse_list() {
  local n=0 line name="" rest fields
  while IFS= read -r line || [[ -n "$line" ]]; do
    n=$((n + 1))
    if [[ -z "${line//[[:space:]]/}" ]]; then name=""; continue; fi
    if [[ "$line" == \#* ]]; then name="${line#\#}"; name="${name# }"; continue; fi
    rest="$line"
    fields=()
    while [[ "$rest" == *" ||| "* ]]; do
      fields+=("${rest%% ||| *}")
      rest="${rest#* ||| }"
    done
    fields+=("$rest")
    if [[ ${#fields[@]} -ne 5 ]]; then
      echo "mutation_check: $list:$n: expected 5 fields separated by ' ||| ', got ${#fields[@]}" >&2
      exit 2
    fi
    [[ -n "$name" ]] || name="${fields[0]}:${fields[1]:0:40}"
    if [[ -n "$only" && "$name" != *"$only"* && "${fields[0]}" != *"$only"* ]]; then name=""; continue; fi
    names+=("$name") files+=("${fields[0]}") originals+=("${fields[1]}") replacements+=("${fields[2]}")
    regexes+=("${fields[3]}") targets+=("${fields[4]}") lines+=("$n")
    name=""
  done <"$list"
}

# Replaces ORIGINAL (exactly one occurrence) by REPLACEMENT in FILE; "\n" is a line break. Status 3 when
# ORIGINAL does not occur exactly once.
apply_mutation() {
  python3 - "$1" "$2" "$3" <<'EOF'
import sys
path, old, new = sys.argv[1], sys.argv[2].replace("\\n", "\n"), sys.argv[3].replace("\\n", "\n")
text = open(path, encoding="utf-8").read()
count = text.count(old)
if count != 1:
    print(f"the original text occurs {count} times in {path}", file=sys.stderr)
    sys.exit(3)
open(path, "w", encoding="utf-8").write(text.replace(old, new, 1))
EOF
}

build_targets() {  # targets... ; output in $logs/build.log
  # shellcheck disable=SC2068
  nice -n 10 cmake --build "$build" -j "$jobs" --target $@ >"$logs/build.log" 2>&1
}

# failing test names of a ctest log, on one line
failed_tests() {
  sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\) (.*/\1/p' "$1" | tr '\n' ' ' | sed 's/ $//'
}

parse_list
[[ ${#names[@]} -gt 0 ]] || { echo "mutation_check: no mutations selected" >&2; exit 2; }
echo "mutation_check: ${#names[@]} mutations from $list"
echo "mutation_check: scratch copy $scratch, build $build"
sync_scratch
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$scratch" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMOBMANIP_BUILD_TESTS=ON \
    -DMOBMANIP_BUILD_SIM=ON -DMOBMANIP_BUILD_EXAMPLES=OFF -DMOBMANIP_WARNINGS_AS_ERRORS=ON >"$logs/configure.log" 2>&1 ||
    { echo "mutation_check: configure failed, see $logs/configure.log" >&2; exit 2; }
fi

# ---- baseline: every listed test builds and passes unmutated -----------------------------------------
all_targets="$(printf '%s\n' "${targets[@]}" | tr ' ' '\n' | sed '/^$/d' | sort -u | tr '\n' ' ')"
echo "mutation_check: building $all_targets"
build_targets $all_targets || { echo "mutation_check: the unmutated tree does not build, see $logs/build.log" >&2; exit 2; }
for i in "${!names[@]}"; do
  count="$(ctest --test-dir "$build" -N -R "${regexes[$i]}" | sed -n 's/^Total Tests: //p')"
  if [[ "${count:-0}" -eq 0 ]]; then
    echo "mutation_check: $list:${lines[$i]}: the regex '${regexes[$i]}' selects no test" >&2
    exit 2
  fi
done
baseline_regex="$(printf '(%s)|' "${regexes[@]}")"
baseline_regex="${baseline_regex%|}"
echo "mutation_check: baseline (the listed tests, unmutated)"
if ! nice -n 10 ctest --test-dir "$build" -R "$baseline_regex" -j "$jobs" --timeout 900 >"$logs/baseline.log" 2>&1; then
  echo "mutation_check: tests fail without any mutation: $(failed_tests "$logs/baseline.log") (see $logs/baseline.log)" >&2
  exit 2
fi

# ---- one mutation at a time ---------------------------------------------------------------------------
killed=0 survived=0 invalid=0
report=()
for i in "${!names[@]}"; do
  file="$scratch/${files[$i]}"
  label="${names[$i]} (${files[$i]}, $(basename "$list"):${lines[$i]})"
  echo "mutation_check: [$((i + 1))/${#names[@]}] ${names[$i]}"
  if [[ ! -f "$file" ]]; then
    report+=("INVALID   $label: no such file")
    invalid=$((invalid + 1))
    continue
  fi
  cp "$file" "$backup"
  pending="$file"
  if ! apply_mutation "$file" "${originals[$i]}" "${replacements[$i]}" 2>"$logs/apply.log"; then
    restore
    report+=("INVALID   $label: $(cat "$logs/apply.log")")
    invalid=$((invalid + 1))
    continue
  fi
  log="$logs/mutation_${lines[$i]}.log"
  # shellcheck disable=SC2086
  if ! build_targets ${targets[$i]}; then
    cp "$logs/build.log" "$log"
    report+=("INVALID   $label: does not compile (see $log)")
    invalid=$((invalid + 1))
  elif nice -n 10 ctest --test-dir "$build" -R "${regexes[$i]}" -j "$jobs" --timeout 900 --output-on-failure >"$log" 2>&1; then
    report+=("SURVIVED  $label: '${regexes[$i]}' passes")
    survived=$((survived + 1))
  else
    report+=("killed    $label: by $(failed_tests "$log")")
    killed=$((killed + 1))
  fi
  restore
done

# rebuild the restored tree so that the build directory matches the sources again
build_targets $all_targets || true

echo
echo "mutation_check: results"
printf '  %s\n' "${report[@]}"
echo "mutation_check: ${#names[@]} mutations: $killed killed, $survived survived, $invalid invalid"
if [[ $survived -gt 0 ]]; then exit 1; fi
if [[ $invalid -gt 0 ]]; then exit 2; fi
exit 0
