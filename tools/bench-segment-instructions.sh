#!/usr/bin/env bash
# Instructions per cloud of the segmenter (the pipeline call, inclusive; no file I/O), counted by
# callgrind: unlike milliseconds they repeat exactly for the same binary and clouds, whatever else
# the machine is doing, so two builds can be compared on a shared, noisy machine. Each binary
# segments the same clouds with one thread (its first cloud twice: the warm-up).
# The 128 x 512 and 128 x 2048 (OS1-128) sets and the authors' dense 25k cut of the first, as in
# tools/bench-segment-goals.sh.
# Usage: [COUNT=5] tools/bench-segment-instructions.sh [CONFIG] [TRELLIS...]
#        (default: improved, this build's trellis; name a second binary, e.g. an older checkout's,
#        to compare)
# Environment: BUILD_DIR (default build), BENCH_DIR (default $BUILD_DIR/bench-segment).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
BENCH_DIR=${BENCH_DIR:-$BUILD_DIR/bench-segment}
CONFIG=${1:-improved}
shift || true
COUNT=${COUNT:-5}
binaries=("$@")
[[ ${#binaries[@]} -gt 0 ]] || binaries=("$BUILD_DIR/src/trellis")
command -v valgrind >/dev/null || tools/install-deps.sh
[[ -x "${binaries[0]}" ]] || { tools/install-deps.sh; BUILD_DIR="$BUILD_DIR" tools/build.sh; }
TRELLIS=${binaries[0]}

set512="$BENCH_DIR/instructions-512-$COUNT" set25k="$BENCH_DIR/instructions-25k-$COUNT"
set2048="$BENCH_DIR/instructions-2048-$COUNT"
[[ -f "$set512/manifest.jsonl" ]] || "$TRELLIS" generate --scene scenes/eval_reticular.yaml --count "$COUNT" --seed 7 \
  --out "$set512" --force >/dev/null
[[ -f "$set2048/manifest.jsonl" ]] || "$TRELLIS" generate --scene scenes/eval_reticular.yaml \
  --sensor sensors/os1-128-2048.yaml --count "$COUNT" --seed 7 --out "$set2048" --force >/dev/null
[[ -d "$set25k/clouds" ]] || "$TRELLIS" dataset cut --in "$set512" --out "$set25k" --points 25000 >/dev/null

# Inclusive instructions of runPipeline (the segmenter proper) per segmented cloud.
count() {  # binary set
  local work; work=$(mktemp -d)
  valgrind --tool=callgrind --callgrind-out-file="$work/out" "$1" segment --config "$CONFIG" --in "$2" \
    --out "$work/pred" --threads 1 >/dev/null 2>&1
  callgrind_annotate --inclusive=yes "$work/out" 2>/dev/null |
    awk -v runs=$((COUNT + 1)) '/runPipeline</ { gsub(",", "", $1); if ($1 + 0 > best) best = $1 + 0 }  # numbers, not strings
                                END { printf "%10.1f", best / runs / 1e6 }'
  rm -rf "$work"
}
echo "config $CONFIG, $COUNT clouds of eval_reticular.yaml (+1 warm-up), 1 thread; million instructions per cloud"
printf "%-50s %10s %10s %10s\n" binary "128x512" "128x2048" "dense 25k"
for b in "${binaries[@]}"; do
  printf "%-50s %s %s %s\n" "$b" "$(count "$b" "$set512")" "$(count "$b" "$set2048")" "$(count "$b" "$set25k")"
done
