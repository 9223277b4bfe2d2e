#!/usr/bin/env bash
# Per-point agreement of the two segmenter implementations on a dataset: segments DATA with every
# config given (default: the paper's five variants) with `reference` (PCL classes) and `fast`,
# then prints per config the share of returns both label identically, the points that differ,
# each implementation's micro F1 (trellis evaluate) and median ms per cloud.
# The two RANSACs draw different hypotheses, so in some clouds they fit different ground planes
# and everything downstream differs. To tell that apart, the paper's coarse split alone (the
# `split` run: without_fine with its density filter off) is compared too, and each config's
# agreement is also given over the clouds where both splits are identical, i.e. where the stages
# after RANSAC got the same input ("same split"; all clouds for configs without a coarse stage).
#
# Usage: tools/agreement.sh DATA [CONFIG...]
#   DATA    a folder of clouds (DATA/clouds/*.pcd: trellis generate or trellis dataset cut)
#   CONFIG  shipped config names or paths (default: ratio module hybrid without_coarse without_fine)
# Environment: BUILD_DIR (default build), OUT (default $BUILD_DIR/agreement/<DATA's name>),
#              THREADS (default 2; timings are per cloud either way, but 1 is quieter).
set -euo pipefail
cd "$(dirname "$0")/.."
[[ $# -ge 1 ]] || { sed -n '2,17p' "$0"; exit 2; }
DATA=$1
shift
CONFIGS=("$@")
[[ ${#CONFIGS[@]} -gt 0 ]] || CONFIGS=(ratio module hybrid without_coarse without_fine)
BUILD_DIR=${BUILD_DIR:-build}
TRELLIS="$BUILD_DIR/src/trellis"
OUT=${OUT:-$BUILD_DIR/agreement/$(basename "$DATA")}
THREADS=${THREADS:-2}
PYTHON=/usr/bin/python3  # Debian's, which has numpy
[[ -x "$TRELLIS" ]] || { echo "agreement.sh: $TRELLIS not built (tools/build.sh)" >&2; exit 1; }
mkdir -p "$OUT"
# The coarse split alone: without_fine.yaml with `name: split` and its density section off.
# (the density block is its unindented key and the indented lines after it)
awk '/^[^ #]/ { skip = ($0 ~ /^density:/) } !skip' segmenter/configs/without_fine.yaml |
  sed -e 's/^name: .*/name: split/' > "$OUT/split.yaml"
printf 'density:\n  enabled: false\n' >> "$OUT/split.yaml"

for config in "$OUT/split.yaml" "${CONFIGS[@]}"; do
  name=$(basename "$config" .yaml)
  for implementation in reference fast; do
    pred="$OUT/$name-$implementation"
    "$TRELLIS" segment --config "$config" --implementation "$implementation" --in "$DATA" --out "$pred" \
      --threads "$THREADS" > "$pred.log"
    "$TRELLIS" evaluate --truth "$DATA" --pred "$pred" --out "$pred-eval" --samples 0 > /dev/null
  done
done

PYTHONPATH=tools "$PYTHON" - "$OUT" "${CONFIGS[@]}" <<'EOF'
import json, os, sys
import numpy as np
from pcd_fields import read_pcd

def read_labels(path):
    """x and label of a binary PCD (tools/pcd_fields.py)."""
    data = read_pcd(path)
    return np.isfinite(data["x"]), data["label"]

def micro_f1(pred_dir):
    with open(pred_dir + "-eval/summary.json") as f:
        return json.load(f)["micro"]["f1"]

def median_ms(pred_dir):
    with open(pred_dir + ".log") as f:
        words = f.read().split()
    return float(words[words.index("median") + 1]) if "median" in words else float("nan")

def compare(out, name):
    """Per cloud: (returns, points labelled differently)."""
    ref_dir, fast_dir = f"{out}/{name}-reference", f"{out}/{name}-fast"
    result = {}
    for cloud in sorted(os.listdir(ref_dir + "/clouds")):
        valid, ref = read_labels(f"{ref_dir}/clouds/{cloud}")
        _, fast = read_labels(f"{fast_dir}/clouds/{cloud}")
        result[cloud] = (int(valid.sum()), int((ref[valid] != fast[valid]).sum()))
    return result

def has_coarse(pred_dir):
    with open(pred_dir + "/segment.yaml") as f:
        lines = f.read().splitlines()
    return lines[lines.index("coarse:") + 1].split() == ["enabled:", "true"]

def share(counts, clouds):
    returns = sum(counts[c][0] for c in clouds)
    differ = sum(counts[c][1] for c in clouds)
    return returns, differ, 100.0 * (returns - differ) / returns if returns else None

out = sys.argv[1]
split = compare(out, "split")
same_split = [c for c in split if split[c][1] == 0]
returns, differ, agree = share(split, split)
print(f"coarse split alone: {differ} of {returns} returns differ ({agree:.3f} % agree); "
      f"identical in {len(same_split)} of {len(split)} clouds")
print(f"{'config':<16}{'returns':>9}{'differ':>8}{'agree %':>9}{'same split: clouds':>20}{'differ':>8}{'agree %':>9}"
      f"{'F1 ref':>8}{'F1 fast':>8}{'ms ref':>8}{'ms fast':>8}")
for config in sys.argv[2:]:
    name = os.path.basename(config)
    name = name[:-5] if name.endswith(".yaml") else name
    ref_dir, fast_dir = f"{out}/{name}-reference", f"{out}/{name}-fast"
    counts = compare(out, name)
    returns, differ, agree = share(counts, counts)
    subset = [c for c in counts if c in same_split] if has_coarse(fast_dir) else list(counts)
    _, subset_differ, subset_agree = share(counts, subset)
    subset_agree = f"{subset_agree:.3f}" if subset_agree is not None else "-"
    print(f"{name:<16}{returns:>9}{differ:>8}{agree:>9.3f}{len(subset):>20}{subset_differ:>8}{subset_agree:>9}"
          f"{micro_f1(ref_dir):>8.4f}{micro_f1(fast_dir):>8.4f}{median_ms(ref_dir):>8.1f}{median_ms(fast_dir):>8.1f}")
EOF
