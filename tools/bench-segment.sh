#!/usr/bin/env bash
# Segmenter speed, single thread: ms per 128 x 512 cloud (median and p90 of the `total` rows of
# timings.csv; segmenter only, no I/O, warm-up excluded) for the reference (PCL) and the fast
# implementation in the same run, and their ratio.
#
# Usage: [REPEATS=3] tools/bench-segment.sh [CONFIG] [CLOUD_DIR]
#   CONFIG     segmenter config (default segmenter/configs/hybrid.yaml)
#   CLOUD_DIR  folder of >= 50 clouds; default: generated once into $BENCH_DIR/eval
#              (trellis generate --scene scenes/eval_reticular.yaml --count 50 --seed 7)
# Environment: BUILD_DIR (default build; configured and built if trellis is missing),
#              BENCH_DIR (default $BUILD_DIR/bench-segment).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
BENCH_DIR=${BENCH_DIR:-$BUILD_DIR/bench-segment}
CONFIG=${1:-segmenter/configs/hybrid.yaml}
TRELLIS="$BUILD_DIR/src/trellis"

[[ -x "$TRELLIS" ]] || { tools/install-deps.sh; BUILD_DIR="$BUILD_DIR" tools/build.sh; }

CLOUDS=${2:-}
if [[ -z "$CLOUDS" ]]; then
  CLOUDS="$BENCH_DIR/eval_reticular"
  if [[ $(ls "$CLOUDS/clouds"/*.pcd 2>/dev/null | wc -l) -lt 50 ]]; then
    "$TRELLIS" generate --scene scenes/eval_reticular.yaml --count 50 --seed 7 --out "$CLOUDS" >/dev/null
  fi
fi

# median and p90 (nearest rank) of the `total` rows of a timings.csv
stats() {
  awk -F, '$2 == "total" { print $3 }' "$1" | sort -g | awk '
    { v[NR] = $1 }
    END {
      if (NR == 0) { print "nan nan 0"; exit }
      m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
      p = int(0.9 * NR + 0.999999); if (p < 1) p = 1
      printf "%.3f %.3f %d\n", m, v[p], NR
    }'
}

# The machine is shared and noisy: the fast path runs REPEATS times (default 3) around the
# reference run, and the median of its per-run medians is reported with the spread.
REPEATS=${REPEATS:-3}
declare -A MEDIAN
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
printf "%-10s %10s %10s %7s   (%s, 1 thread)\n" implementation "median ms" "p90 ms" clouds "$CONFIG"
fast_medians=()
run() {  # implementation tag
  local out="$BENCH_DIR/pred-$2"
  "$TRELLIS" segment --config "$CONFIG" --in "$CLOUDS" --out "$out" --threads 1 --implementation "$1" >/dev/null
  read -r median p90 count < <(stats "$out/timings.csv")
  printf "%-10s %10s %10s %7s\n" "$1" "$median" "$p90" "$count"
}
for ((k = 0; k < REPEATS; k++)); do
  run fast "fast-$k"
  fast_medians+=("$median")
  if ((k == 0)); then
    run reference reference
    MEDIAN[reference]=$median
  fi
done
MEDIAN[fast]=$(printf "%s\n" "${fast_medians[@]}" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
echo "fast, median of $REPEATS runs: ${MEDIAN[fast]} ms (runs: ${fast_medians[*]})"
awk -v r="${MEDIAN[reference]}" -v f="${MEDIAN[fast]}" 'BEGIN { printf "speed-up (median reference / median fast): %.1fx\n", r / f }'
