#!/usr/bin/env bash
# The segmenter's speed goals (issue 10), single thread, medians in one run: ms per cloud of
# `improved` (fast) on the evaluation scene at 128 x 512 and 128 x 2048 (OS1-128) and on the
# authors' dense 25k-point protocol, with the reference implementation on the 512-column set as
# the machine's yardstick in the same run. Goals: <= 5 ms, <= 15 ms, <= 25 ms.
# Usage: [COUNT=50] tools/bench-segment-goals.sh [CONFIG]     (default: improved)
# Environment: BUILD_DIR (default build), BENCH_DIR (default $BUILD_DIR/bench-segment).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
BENCH_DIR=${BENCH_DIR:-$BUILD_DIR/bench-segment}
CONFIG=${1:-improved}
COUNT=${COUNT:-50}
TRELLIS="$BUILD_DIR/src/trellis"
[[ -x "$TRELLIS" ]] || { tools/install-deps.sh; BUILD_DIR="$BUILD_DIR" tools/build.sh; }

made() { [[ $(ls "$1/clouds"/*.pcd 2>/dev/null | wc -l) -ge $COUNT ]]; }
set512="$BENCH_DIR/eval-512-$COUNT" set2048="$BENCH_DIR/eval-2048-$COUNT" set25k="$BENCH_DIR/eval-25k-$COUNT"
made "$set512" || "$TRELLIS" generate --scene scenes/eval_reticular.yaml --count "$COUNT" --seed 7 --out "$set512" >/dev/null
made "$set2048" || "$TRELLIS" generate --scene scenes/eval_reticular.yaml --sensor sensors/os1-128-2048.yaml \
  --count "$COUNT" --seed 7 --out "$set2048" >/dev/null
made "$set25k" || "$TRELLIS" dataset cut --in "$set512" --out "$set25k" --points 25000 >/dev/null

# median and p90 (nearest rank) of the `total` rows of a timings.csv
stats() {
  awk -F, '$2 == "total" { print $3 }' "$1" | sort -g | awk '
    { v[NR] = $1 }
    END {
      m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
      p = int(0.9 * NR + 0.999999); if (p < 1) p = 1
      printf "%8.2f %8.2f %5d", m, v[p], NR
    }'
}
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); config $CONFIG, 1 thread, segmenter only"
printf "%-34s %8s %8s %5s  %s\n" set "median" "p90" clouds goal
row() {  # label set implementation goal
  local out="$BENCH_DIR/goals-pred"
  rm -rf "$out"
  "$TRELLIS" segment --config "$CONFIG" --implementation "$3" --in "$2" --out "$out" --threads 1 >/dev/null
  printf "%-34s %s  %s\n" "$1" "$(stats "$out/timings.csv")" "$4"
}
row "OS1-128 512 x 128, fast" "$set512" fast "<= 5 ms"
row "OS1-128 2048 x 128, fast" "$set2048" fast "<= 15 ms"
row "dense 25k points (authors'), fast" "$set25k" fast "<= 25 ms"
row "OS1-128 512 x 128, reference" "$set512" reference "(yardstick)"
