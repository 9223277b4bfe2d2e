#!/usr/bin/env bash
# How many second returns a lattice scene gives (README "Dual return"): draws each scene with the
# dual-return sensor (sensors/os1-128-dual.yaml), then counts, over every pixel, the first returns,
# the second returns (clouds2/), which classes the two returns of a pixel come from, and how far
# apart they lie. Prints a Markdown table per scene.
# Usage: tools/second-returns.sh [--count N] [--seed S] [--sensor FILE] [--out DIR] [SCENE...]
# Defaults: 10 clouds, seed 1, sensors/os1-128-dual.yaml, out/second-returns, and the scenes
# eval_reticular, truss_crossed and pylon. TRELLIS=path picks the binary (default build/src/trellis).
set -euo pipefail
cd "$(dirname "$0")/.."
count=10 seed=1 sensor=sensors/os1-128-dual.yaml out=out/second-returns scenes=()
while [ $# -gt 0 ]; do
  case "$1" in
    --count | --seed | --sensor | --out)
      [ $# -ge 2 ] || { echo "second-returns.sh: $1 needs a value (see the header of $0)" >&2; exit 2; }
      case "$1" in
        --count) count=$2 ;;
        --seed) seed=$2 ;;
        --sensor) sensor=$2 ;;
        --out) out=$2 ;;
      esac
      shift 2 ;;
    -*) echo "second-returns.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
    *) scenes+=("$1"); shift ;;
  esac
done
[ ${#scenes[@]} -gt 0 ] || scenes=(scenes/eval_reticular.yaml scenes/truss_crossed.yaml scenes/pylon.yaml)
trellis=${TRELLIS:-build/src/trellis}
[ -x "$trellis" ] || { echo "second-returns.sh: $trellis is not built (tools/build.sh)" >&2; exit 2; }
mkdir -p "$out"
for scene in "${scenes[@]}"; do
  data="$out/$(basename "$scene" .yaml)"
  rm -rf "$data"
  "$trellis" generate --scene "$scene" --sensor "$sensor" --count "$count" --seed "$seed" --out "$data" > /dev/null
  [ -d "$data/clouds2" ] || { echo "second-returns.sh: $sensor wrote no second returns (not a _DUAL profile?)" >&2; exit 2; }
  echo "### $(basename "$scene"), $count clouds, seed $seed, $(basename "$sensor")"
  echo
  PYTHONPATH=tools /usr/bin/python3 - "$data" <<'EOF'
import os, sys
import numpy as np
from pcd_fields import read_pcd

CLASSES = ["none", "ground", "structure", "parallelepiped", "tree", "robot", "other"]

data = sys.argv[1]
firsts = seconds = structure_firsts = structure_with_second = 0
pairs = {}
separations = []
for name in sorted(os.listdir(os.path.join(data, "clouds"))):
    first = read_pcd(os.path.join(data, "clouds", name))
    second = read_pcd(os.path.join(data, "clouds2", name))
    hit1 = np.isfinite(first["x"])
    hit2 = np.isfinite(second["x"])
    firsts += int(hit1.sum())
    seconds += int(hit2.sum())
    structure = hit1 & (first["label"] == 2)
    structure_firsts += int(structure.sum())
    structure_with_second += int((structure & hit2).sum())
    for a, b in zip(first["label"][hit2], second["label"][hit2]):
        pairs[(int(a), int(b))] = pairs.get((int(a), int(b)), 0) + 1
    separations.append(np.abs(second["range"][hit2].astype(np.int64) - first["range"][hit2].astype(np.int64)))
separations = np.concatenate(separations) / 1000.0
print(f"| first returns | second returns | share | structure first returns with a second | separation p10 / median / p90 (m) |")
print(f"|---|---|---|---|---|")
sep = (f"{np.percentile(separations, 10):.2f} / {np.median(separations):.2f} / {np.percentile(separations, 90):.2f}"
       if separations.size else "-")
print(f"| {firsts} | {seconds} | {100.0 * seconds / max(firsts, 1):.2f} % | "
      f"{100.0 * structure_with_second / max(structure_firsts, 1):.2f} % | {sep} |")
print()
print("| first return → second return | second returns | share |")
print("|---|---|---|")
for (a, b), n in sorted(pairs.items(), key=lambda item: -item[1]):
    print(f"| {CLASSES[a]} → {CLASSES[b]} | {n} | {100.0 * n / max(seconds, 1):.1f} % |")
print()
EOF
done
