#!/usr/bin/env bash
# The real-vs-simulated realism table of the README: draws scenes/street_os1.yaml with the real
# unit's sensor file as Trellis models it today (sensors/os1-128-street.yaml, "ideal") and with the
# realistic effects on (sensors/os1-128-street-realistic.yaml), then sets both beside the three real
# OS1-128 frames with `trellis realism`, which prints the table and writes OUT/realism.md and PNGs.
# Usage: tools/realism-street.sh [--real DIR] [--count N] [--seed S] [--out DIR]
# Defaults: ../shared/reference/real-os1 (beside the repository), 3 clouds, seed 1, out/realism.
# TRELLIS=path picks the binary (default build/src/trellis).
set -euo pipefail
cd "$(dirname "$0")/.."
real=../shared/reference/real-os1 count=3 seed=1 out=out/realism
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || { echo "realism-street.sh: $1 needs a value (see the header of $0)" >&2; exit 2; }
  case "$1" in
    --real) real=$2 ;;
    --count) count=$2 ;;
    --seed) seed=$2 ;;
    --out) out=$2 ;;
    *) echo "realism-street.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
  shift 2
done
trellis=${TRELLIS:-build/src/trellis}
[ -x "$trellis" ] || { echo "realism-street.sh: $trellis is not built (tools/build.sh)" >&2; exit 2; }
[ -d "$real" ] || { echo "realism-street.sh: $real: no such folder of real frames (give --real DIR)" >&2; exit 2; }
mkdir -p "$out"
for model in ideal realistic; do
  sensor=sensors/os1-128-street.yaml
  [ "$model" = realistic ] && sensor=sensors/os1-128-street-realistic.yaml
  rm -rf "$out/$model"
  "$trellis" generate --scene scenes/street_os1.yaml --sensor "$sensor" --count "$count" --seed "$seed" \
    --out "$out/$model" > /dev/null
done
"$trellis" realism --set "real=$real" --set "ideal=$out/ideal" --set "realistic=$out/realistic" --out "$out"
