#!/usr/bin/env bash
# Runs every libFuzzer target (tests/fuzz/) for a bounded time, each from its seeds (the shipped
# scenes, sensors and configs, tests/fuzz/seeds) plus the kept crash inputs (tests/fuzz/regressions).
#   tools/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     default 60 s, every target
#   tools/fuzz.sh 3600 pcd                             one target for an hour
# Builds the targets with tools/sanitize.sh (ASan + UBSan, its build folder). The corpus grows in
# BUILD_DIR/fuzz-corpus/TARGET across runs; a crash leaves BUILD_DIR/fuzz-crashes/TARGET-* and
# fails the script: fix the reader, then copy the input to tests/fuzz/regressions/TARGET/.
# Prints each target's executions ("fuzz TARGET: N runs in S s").
# The mutations follow a fixed seed (TRELLIS_FUZZ_SEED, default 1), so that from the same corpus a
# CI run repeats the inputs a longer run here already tried; set another seed to explore anew.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scene sensor pcd segmenter_config manifest)
build_dir="${BUILD_DIR:-build-sanitize}"
export BUILD_DIR="$build_dir"

fuzzers=()
for t in "${targets[@]}"; do fuzzers+=("fuzz_$t"); done
SANITIZE_TARGETS="${fuzzers[*]}" SANITIZE_TEST=0 tools/sanitize.sh

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tools/sanitize.supp"
failed=()
for t in "${targets[@]}"; do
  corpus="$build_dir/fuzz-corpus/$t"
  crashes="$build_dir/fuzz-crashes"
  mkdir -p "$corpus" "$crashes"
  # libFuzzer reads folders only: the seeds (files and folders, tests/fuzz/CMakeLists.txt) are
  # gathered into one.
  seeds="$build_dir/fuzz-seeds/$t"
  rm -rf "$seeds" && mkdir -p "$seeds"
  while IFS= read -r seed; do
    [ -z "$seed" ] && continue
    if [ -d "$seed" ]; then find "$seed" -maxdepth 1 -type f -exec cp {} "$seeds/" \;; else cp "$seed" "$seeds/"; fi
  done < "$build_dir/fuzz-seeds/$t.txt"
  log="$build_dir/fuzz-$t.log"
  # New inputs go to the first folder (the corpus); seeds and regressions are read only.
  # -rss_limit_mb: a reader that allocates what the file claims, not what it holds, is a finding.
  if "$build_dir/tests/fuzz/fuzz_$t" "$corpus" "$seeds" tests/fuzz/regressions/"$t" \
       -max_total_time="$seconds" -seed="${TRELLIS_FUZZ_SEED:-1}" -timeout=30 -rss_limit_mb=2048 -max_len=65536 \
       -artifact_prefix="$crashes/$t-" -print_final_stats=1 > "$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    echo "fuzz $t: $runs runs in $seconds s"
  else
    echo "fuzz $t: FAILED (log $log; input in $crashes/)"
    grep -E 'ERROR|SUMMARY|runtime error|Test unit written' "$log" | head -5 || true
    failed+=("$t")
  fi
done
[ ${#failed[@]} -eq 0 ] || { echo "fuzz: ${failed[*]} found a crash"; exit 1; }
