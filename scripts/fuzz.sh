#!/usr/bin/env bash
# Runs the libFuzzer targets of a LEGIK_FUZZ build for a bounded number of inputs each.
#   scripts/fuzz.sh [BUILD_DIR] [RUNS] [MAX_SECONDS_PER_TARGET]   (default: build-asan 20000 240)
# Seeds: the repo's URDFs and robot descriptions plus fuzz/seeds/ (mutations with absurd
# numbers). Fails on a crash, a hang (-timeout per input), a sanitizer report, a loader error
# that is not one line naming the file, or a loaded model with non-finite kinematics.
# New inputs go to a scratch corpus; a failing input is kept as fuzz-<target>-crash-* here.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$here/build-asan"}
runs=${2:-20000}
seconds=${3:-240}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

mkdir -p "$scratch/urdf" "$scratch/description" "$scratch/urdf.seeds" "$scratch/description.seeds" \
  "$scratch/terrain" "$scratch/terrain.seeds"
cp "$here"/robots/*/*.urdf "$here"/fuzz/seeds/urdf/* "$scratch/urdf.seeds/"
cp "$here"/robots/littledog/*.robot.json "$here"/fuzz/seeds/description/* "$scratch/description.seeds/"
cp "$here"/fuzz/seeds/terrain/* "$scratch/terrain.seeds/"

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/fuzz/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
for target in urdf description terrain; do
  exe="$build/fuzz/${target/description/robot_description}_fuzzer"
  [ "$target" = terrain ] && exe="$build/fuzz/terrain_file_fuzzer"
  echo "fuzz: $(basename "$exe"), $runs inputs (at most $seconds s)"
  # -timeout: an input taking over 10 s is a hang; -rss_limit_mb: a runaway allocation fails.
  "$exe" -runs="$runs" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$here/fuzz-$target-" \
    "$scratch/$target" "$scratch/$target.seeds" 2>&1 | grep -v '^#[0-9]' || { echo "fuzz: $target failed"; exit 1; }
done
