#!/usr/bin/env bash
# Reproduces the ICINCO 2023 paper's Table 1 on a fresh evaluation set: generates --count clouds of
# scenes/eval_reticular.yaml (default 904, as the paper), runs every variant with the `reference`
# implementation (PCL stages, the authors' values) plus `improved` on the fast path, and prints
# P R F1 TP FP TN FN ms with the paper's row beside each - then each paper variant's F1 on the
# fast path beside the reference's - for two protocols:
#   full  - the full OS1-128 scans (Trellis's default)
#   paper - each cloud cut to 25,000 points by dropping ground points only, as the authors did.
# Usage: tools/table1.sh [--count N] [--seed S] [--threads T] [--out DIR] [--protocol full|paper|both]
#                        [--scene FILE] [--variants "ratio module ..."] [--reuse]
# --reuse keeps an existing generated set in --out (to rerun some variants); TRELLIS=path picks
# the binary (default build/src/trellis).
set -euo pipefail
cd "$(dirname "$0")/.."

count=904 seed=2023 threads=0 out=out/table1 protocol=both scene=scenes/eval_reticular.yaml reuse=0
variants="ratio module hybrid without_coarse without_fine improved"
while [ $# -gt 0 ]; do
  case "$1" in
    --count) count="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --protocol) protocol="$2"; shift 2 ;;
    --scene) scene="$2"; shift 2 ;;
    --variants) variants="$2"; shift 2 ;;
    --reuse) reuse=1; shift ;;
    *) echo "table1.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
done
trellis="${TRELLIS:-build/src/trellis}"
[ -x "$trellis" ] || { tools/install-deps.sh; tools/build.sh; }

start=$(date +%s)
if [ "$reuse" = 1 ] && [ -d "$out/full/data/clouds" ]; then
  echo "reusing the clouds in $out/full/data"
else
  rm -rf "$out"
  mkdir -p "$out"
  "$trellis" generate --scene "$scene" --count "$count" --seed "$seed" --out "$out/full/data" > /dev/null
  echo "generated $count clouds of $scene in $(( $(date +%s) - start )) s -> $out/full/data"
fi
protocols=()
case "$protocol" in
  full) protocols=(full) ;;
  paper) protocols=(paper) ;;
  both) protocols=(full paper) ;;
  *) echo "table1.sh: --protocol must be full, paper or both" >&2; exit 2 ;;
esac
if [[ " ${protocols[*]} " == *" paper "* ]] && [ ! -d "$out/paper/data" ]; then
  "$trellis" dataset cut --in "$out/full/data" --out "$out/paper/data" --points 25000 --seed "$seed"
fi

# Each paper variant runs on both implementations (the table shows the reference, the agreement
# table below it the fast path); improved runs on the fast path.
run() {  # protocol variant implementation name
  "$trellis" segment --config "segmenter/configs/$2.yaml" --implementation "$3" \
    --in "$out/$1/data" --out "$out/$1/pred-$4" --threads "$threads" > /dev/null
  "$trellis" evaluate --truth "$out/$1/data" --pred "$out/$1/pred-$4" --out "$out/$1/eval-$4" > /dev/null
}
for p in "${protocols[@]}"; do
  for v in $variants; do
    if [ "$v" = improved ]; then
      run "$p" "$v" fast "$v"
    else
      run "$p" "$v" reference "$v"
      run "$p" "$v" fast "$v-fast"
    fi
  done
done

python3 - "$out" "$count" "$scene" "${protocols[@]}" <<'PY'
import json, os, sys
out, count, scene, protocols = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
paper = {  # ICINCO 2023 Table 1: P, R, F1, ms (904 clouds of 25,000 points, i7-10700)
    "ratio": (0.6972, 0.9658, 0.7961, 62), "module": (0.9920, 0.9645, 0.9775, 72),
    "hybrid": (0.9922, 0.9643, 0.9775, 72), "without_coarse": (0.9952, 0.4422, 0.6123, 89),
    "without_fine": (0.9935, 0.9575, 0.9744, 31), "improved": None}
for p in protocols:
    title = "full OS1-128 scans" if p == "full" else "paper protocol (25,000 points, ground dropped)"
    print(f"\nTable 1 - {count} clouds of {os.path.basename(scene)}, {title}; micro figures, ms = segmenter p50 per cloud")
    print(f"{'method':<15} {'impl':<9} {'P':>6} {'R':>6} {'F1':>6} {'TP':>9} {'FP':>8} {'TN':>9} {'FN':>8} {'ms':>7}   | paper  P      R      F1     ms")
    for v, ref in paper.items():
        if not os.path.exists(f"{out}/{p}/eval-{v}/summary.json"):
            continue
        s = json.load(open(f"{out}/{p}/eval-{v}/summary.json"))
        m, t = s["micro"], s["timing"]["stages"]["total"]
        fmt = lambda x: f"{x:6.4f}" if isinstance(x, (int, float)) else f"{'-':>6}"
        row = (f"{v:<15} {'fast' if v == 'improved' else 'reference':<9} {fmt(m.get('precision'))} {fmt(m.get('recall'))} "
               f"{fmt(m.get('f1'))} {m['tp']:9d} {m['fp']:8d} {m['tn']:9d} {m['fn']:8d} {t['p50_ms']:7.1f}   |")
        row += f" {ref[0]:.4f} {ref[1]:.4f} {ref[2]:.4f} {ref[3]:4d}" if ref else "  (not in the paper)"
        print(row)
    print(f"\nfast vs reference, same clouds ({p}): micro F1, |delta F1| (goal <= 0.005), fast ms = p50 per cloud")
    for v in paper:
        a, b = f"{out}/{p}/eval-{v}/summary.json", f"{out}/{p}/eval-{v}-fast/summary.json"
        if v == "improved" or not (os.path.exists(a) and os.path.exists(b)):
            continue
        ref, fast = json.load(open(a)), json.load(open(b))
        fr, ff = ref["micro"].get("f1"), fast["micro"].get("f1")
        if fr is None or ff is None:
            continue
        print(f"  {v:<15} reference {fr:.4f}  fast {ff:.4f}  delta {abs(ff - fr):.4f}  "
              f"fast ms {fast['timing']['stages']['total']['p50_ms']:6.1f}")
PY
echo "total $(( $(date +%s) - start )) s; per-cloud CSVs and HTML reports under $out/*/eval-*/"
