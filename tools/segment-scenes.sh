#!/usr/bin/env bash
# How a segmenter config does across the shipped lattice scenes: generates --count fresh clouds of
# each scene, segments them (fast path unless --implementation says otherwise), evaluates, and
# prints micro P R F1, false positives by class and the segmenter's p50 ms per cloud.
# Usage: tools/segment-scenes.sh [--config NAME|FILE] [--implementation fast|reference]
#                                [--count N] [--seed S] [--threads T] [--out DIR] [--scenes "a b"]
# Defaults: improved, fast, 50 clouds, seed 99, all cores, out/segment-scenes,
# scenes eval_reticular truss_orthogonal truss_crossed pylon. TRELLIS=path picks the binary.
set -euo pipefail
cd "$(dirname "$0")/.."

config=improved implementation=fast count=50 seed=99 threads=0 out=out/segment-scenes
scenes="eval_reticular truss_orthogonal truss_crossed pylon"
while [ $# -gt 0 ]; do
  case "$1" in
    --config) config="$2"; shift 2 ;;
    --implementation) implementation="$2"; shift 2 ;;
    --count) count="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --scenes) scenes="$2"; shift 2 ;;
    *) echo "segment-scenes.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
done
trellis="${TRELLIS:-build/src/trellis}"
[ -x "$trellis" ] || { tools/install-deps.sh; tools/build.sh; }

printf "%-18s %6s %6s %6s %8s %8s  %-28s %s\n" scene P R F1 FP FN "false positives by class" "p50 ms"
for scene in $scenes; do
  data="$out/$scene-$count-$seed"
  mkdir -p "$out"
  if ! { [ -f "$data/manifest.jsonl" ] && [ "$(wc -l < "$data/manifest.jsonl")" -ge "$count" ]; }; then
    "$trellis" generate --scene "scenes/$scene.yaml" --count "$count" --seed "$seed" --out "$data" \
      --threads "$threads" > /dev/null 2> "$out/generate-$scene.log" || { cat "$out/generate-$scene.log" >&2; exit 1; }
  fi
  "$trellis" segment --config "$config" --implementation "$implementation" --in "$data" \
    --out "$out/pred-$scene" --threads "$threads" > /dev/null
  "$trellis" evaluate --truth "$data" --pred "$out/pred-$scene" --out "$out/eval-$scene" > /dev/null
  python3 - "$out/eval-$scene/summary.json" "$scene" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
m, t = s["micro"], s["timing"]["stages"]["total"]
fp = ", ".join(f"{c['class']} {c['false_positives']}" for c in s["false_positives_by_class"] if c["false_positives"])
f = lambda x: f"{x:6.4f}" if isinstance(x, (int, float)) else f"{'-':>6}"
print(f"{sys.argv[2]:<18} {f(m.get('precision'))} {f(m.get('recall'))} {f(m.get('f1'))} {m['fp']:8d} {m['fn']:8d}  "
      f"{fp:<28} {t['p50_ms']:.1f}")
PY
done
echo "($count clouds per scene, seed $seed, config $config, $implementation; reports under $out/eval-*/)"
