#!/usr/bin/env bash
# The libFuzzer targets of a LEGIK_FUZZ build (fuzz/*_fuzzer.cpp), in three modes (docs/fuzzing.md):
#
#   scripts/fuzz.sh [BUILD_DIR] [RUNS] [MAX_SECONDS_PER_TARGET]     (default: build-asan 20000 240)
#     CI's bounded run: each target for RUNS inputs, starting from its committed corpus
#     fuzz/corpus/<target>/ plus its seeds; new inputs go to a scratch directory. Stops at the
#     first finding.
#   scripts/fuzz.sh --minutes N [--build DIR] [--forks K] [TARGET...]
#     A long run: each TARGET (default: all) for N minutes in K processes (-fork=K, default 2),
#     from the committed corpus and the seeds, into a working corpus that grows across long runs,
#     BUILD_DIR/fuzz-corpus/<target>/. Stops a target at its first finding, then goes on.
#     Run it under `nice -n 19` on a shared machine.
#   scripts/fuzz.sh --merge [--build DIR] [TARGET...]
#     Refreshes fuzz/corpus/<target>/: the fewest inputs of the committed and the working corpus
#     that cover what they cover beyond the seeds (libFuzzer -set_cover_merge=1). Commit the result.
#
# Every mode ends with one line per target: inputs executed, the coverage of the corpus
# afterwards (libFuzzer's cov and ft over corpus + seeds), its size in files, the new inputs,
# and the finding. A finding is a crash, a hang (-timeout per input), a runaway allocation
# (-rss_limit_mb), a sanitizer report, a loader error that breaks the message contract
# (fuzz/message_contract.hpp) or a loaded model with non-finite kinematics; the failing input
# is kept as fuzz-<target>-<kind>-<sha1> in the repository root. Exits non-zero on a finding.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

# One line per target: its name (fuzz/<name>.cpp, built as BUILD_DIR/fuzz/<name>) and its seeds
# (files or folders below the repository, globs allowed). Its corpus is fuzz/corpus/<name>/.
# Adding a target: fuzz/<name>.cpp (fuzz/CMakeLists.txt builds every fuzz/*_fuzzer.cpp) and a line here.
targets=(
  "urdf_fuzzer               robots/*/*.urdf fuzz/seeds/urdf"
  "robot_description_fuzzer  robots/littledog/*.robot.json fuzz/seeds/description"
  "terrain_file_fuzzer       fuzz/seeds/terrain"
  "command_timeline_fuzzer   fuzz/seeds/command"
  "goal_pose_fuzzer          fuzz/seeds/pose"
  "path_file_fuzzer          fuzz/seeds/path"
  "robot_describer_fuzzer    robots/*/*.urdf fuzz/seeds/urdf fuzz/seeds/describe"
)

usage() { sed -n '2,16p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }

mode=ci minutes=0 forks=2 build="$here/build-asan" runs=20000 seconds=240
selected=()
case "${1:-}" in
  --minutes | --merge)
    [ "$1" = --merge ] && mode=merge || { mode=long; minutes=${2:?--minutes needs N}; shift; }
    shift
    while [ $# -gt 0 ]; do
      case "$1" in
        --build) build=${2:?--build needs a directory}; shift 2 ;;
        --forks) forks=${2:?--forks needs K}; shift 2 ;;
        -*) usage ;;
        *) selected+=("$1"); shift ;;
      esac
    done
    [[ "$minutes" =~ ^[0-9]+$ && "$forks" =~ ^[1-9][0-9]*$ ]] || usage ;;
  -*) usage ;;
  *)
    build=${1:-$build} runs=${2:-$runs} seconds=${3:-$seconds} ;;
esac
[[ "$build" = /* ]] || build="$PWD/$build"

# Every fuzz/*_fuzzer.cpp has a line above: a target CI does not run is a target nobody runs.
names=()
for line in "${targets[@]}"; do names+=("${line%% *}"); done
for source in "$here"/fuzz/*_fuzzer.cpp; do
  name=$(basename "$source" .cpp)
  [[ " ${names[*]} " = *" $name "* ]] || { echo "fuzz: $name has no line in scripts/fuzz.sh's targets" >&2; exit 2; }
done
for name in "${selected[@]}"; do
  [[ " ${names[*]} " = *" $name "* ]] || { echo "fuzz: unknown target '$name' (targets: ${names[*]})" >&2; exit 2; }
done
[ ${#selected[@]} -gt 0 ] || selected=("${names[@]}")

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/fuzz/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# -timeout: an input taking over LEGIK_FUZZ_TIMEOUT s (default 10) is a hang; -rss_limit_mb: a
# runaway allocation fails. libFuzzer's clock is the wall's: under `nice -n 19` on a loaded
# machine a 0.35 s input once took over 10 s (docs/fuzzing.md), so raise it there.
timeout=${LEGIK_FUZZ_TIMEOUT:-10}
[[ "$timeout" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz: LEGIK_FUZZ_TIMEOUT must be a whole number of seconds, got '$timeout'" >&2; exit 2; }
limits=(-timeout="$timeout" -rss_limit_mb=2048 -max_len=65536)

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# The targets' own scratch files (robot_describer_fuzzer writes the URDF it describes) go here,
# so that a job killed at a hang or at the time limit leaves nothing behind.
export TMPDIR="$scratch/tmp"
mkdir -p "$TMPDIR"

# seedsOf NAME DIR: copies the target's seeds into DIR (a flat folder, as libFuzzer reads one).
seedsOf() {
  local line
  for line in "${targets[@]}"; do
    [ "${line%% *}" = "$1" ] || continue
    mkdir -p "$2"
    (cd "$here" && for path in ${line#* }; do if [ -d "$path" ]; then cp "$path"/* "$2"/; else cp "$path" "$2"/; fi; done)
  done
}
count() { find "$@" -maxdepth 1 -type f 2>/dev/null | wc -l; }
# coverage EXE DIR...: "cov ft" of running every input of the folders once (libFuzzer -runs=0).
coverage() {
  local exe=$1; shift
  "$exe" -runs=0 "${limits[@]}" "$@" 2>&1 | sed -n 's/^#[0-9]*[[:space:]]*INITED cov: \([0-9]*\) ft: \([0-9]*\).*/\1 \2/p' | tail -1
}
artifacts() { ls "$here"/fuzz-"$1"-* 2>/dev/null || true; }

summary=()
row() { summary+=("$(printf '%-26s %10s %7s %7s %7s %6s %7s  %s' "$@")"); }
printSummary() {
  echo "fuzz: summary ($1)"
  printf '  %-26s %10s %7s %7s %7s %6s %7s  %s\n' target inputs cov ft corpus new time finding
  for line in "${summary[@]}"; do echo "  $line"; done
}
finding=0

for name in "${selected[@]}"; do
  exe="$build/fuzz/$name"
  [ -x "$exe" ] || { echo "fuzz: $exe is not built (cmake -DLEGIK_FUZZ=ON, target $name)" >&2; exit 2; }
  corpus="$here/fuzz/corpus/$name"
  seeds="$scratch/$name.seeds"
  seedsOf "$name" "$seeds"
  mkdir -p "$corpus"
  log="$scratch/$name.log"
  before=$(artifacts "$name")
  start=$SECONDS
  status=0
  case $mode in
    ci)
      echo "fuzz: $name, $runs inputs (at most $seconds s) from $(count "$corpus") corpus inputs and $(count "$seeds") seeds"
      new="$scratch/$name.new"
      mkdir -p "$new"
      "$exe" -runs="$runs" -max_total_time="$seconds" "${limits[@]}" -print_final_stats=1 -print_funcs=0 \
        -artifact_prefix="$here/fuzz-$name-" "$new" "$corpus" "$seeds" >"$log" 2>&1 || status=$?
      inputs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
      read -r cov ft <<<"$(coverage "$exe" "$new" "$corpus" "$seeds")"
      size=$(($(count "$corpus") + $(count "$new")))
      added=$(count "$new") ;;
    long)
      work="$build/fuzz-corpus/$name"
      mkdir -p "$work"
      had=$(count "$work")
      echo "fuzz: $name for $minutes min in $forks processes, from $(count "$corpus") corpus inputs, $(count "$seeds") seeds and $had in $work"
      "$exe" -fork="$forks" -ignore_crashes=0 -ignore_timeouts=0 -ignore_ooms=0 -max_total_time=$((minutes * 60)) \
        "${limits[@]}" -print_funcs=0 -artifact_prefix="$here/fuzz-$name-" "$work" "$corpus" "$seeds" >"$log" 2>&1 || status=$?
      # The fork-mode parent's running count of the inputs its jobs executed (the last job's are
      # not added when the time is up: a lower bound).
      inputs=$(sed -n 's/^#\([0-9]*\): cov:.*/\1/p' "$log" | tail -1)
      read -r cov ft <<<"$(coverage "$exe" "$work" "$corpus" "$seeds")"
      size=$(($(count "$work") + $(count "$corpus")))
      added=$(($(count "$work") - had)) ;;
    merge)
      # Seeds first in the output: their coverage counts as had, and they are removed afterwards
      # (every run reads them from fuzz/seeds/ and the robots anyway).
      merged="$scratch/$name.merged"
      mkdir -p "$merged"
      cp "$seeds"/* "$merged"/
      work="$build/fuzz-corpus/$name"
      had=$(count "$corpus")
      inputs=$(count "$corpus" "$work")
      echo "fuzz: merging $had corpus inputs and $(count "$work") in $work beyond $(count "$seeds") seeds"
      "$exe" -set_cover_merge=1 "${limits[@]}" -artifact_prefix="$here/fuzz-$name-" "$merged" "$corpus" "$work" >"$log" 2>&1 || status=$?
      if [ $status -eq 0 ]; then
        (cd "$seeds" && for f in *; do rm -f "$merged/$f"; done)
        find "$corpus" -maxdepth 1 -type f -delete
        cp "$merged"/* "$corpus"/ 2>/dev/null || true
      fi
      read -r cov ft <<<"$(coverage "$exe" "$corpus" "$seeds")"
      size=$(count "$corpus")
      added=$((size - had)) ;;
  esac
  found=none
  if [ $status -ne 0 ]; then
    found="exit $status"
    for a in $(comm -13 <(echo "$before") <(artifacts "$name")); do found+=", $(basename "$a")"; done
  fi
  row "$name" "${inputs:-?}" "${cov:-?}" "${ft:-?}" "$size" "$added" "$((SECONDS - start)) s" "$found"
  echo "fuzz: ${summary[-1]}"
  if [ $status -ne 0 ]; then
    finding=1
    echo "fuzz: $name: a finding; its log (without the progress lines):"
    grep -v '^#[0-9]' "$log" | tail -200
    [ $mode = long ] || break
  fi
done

case $mode in
  ci) printSummary "bounded run, $runs inputs per target" ;;
  long) printSummary "long run, $minutes min per target, $forks processes" ;;
  merge) printSummary "fuzz/corpus/ refreshed; inputs = the inputs merged" ;;
esac
[ $finding -eq 0 ] || { echo "fuzz: failed"; exit 1; }
