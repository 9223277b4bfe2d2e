#!/usr/bin/env bash
# Sanity check of validation scenes: for each FILE, `trellis validate FILE`, then
# `trellis generate --scene FILE --count N --seed 1 --out OUT/val-NAME --threads 1`, then a table
# from OUT/val-NAME/manifest.jsonl: mean returns per cloud, mean share of every class, the
# smallest and the median structure share, clouds with structure < 1 % of returns, and clouds with no ground.
# Usage: tools/validation/check-scenes.sh [--count N] [--out DIR] FILE...
#   e.g. tools/validation/check-scenes.sh scenes/validation/*.yaml scenes/validation/holdout/*.yaml
# Defaults: 5 clouds, out /tmp. TRELLIS=path picks the binary (default build/src/trellis).
# It generates clouds only; it never runs the segmenter.
set -euo pipefail
cd "$(dirname "$0")/../.."

count=5 out=/tmp files=()
while [ $# -gt 0 ]; do
  case "$1" in
    --count) count="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -*) echo "check-scenes.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
    *) files+=("$1"); shift ;;
  esac
done
[ ${#files[@]} -gt 0 ] || { echo "check-scenes.sh: give at least one scene file" >&2; exit 2; }
trellis="${TRELLIS:-build/src/trellis}"
mkdir -p "$out"

printf "%-28s %-4s %8s %7s %7s %7s %7s %7s %7s %8s %8s %5s %6s\n" scene ok returns ground struct ppiped tree robot other "min str" "med str" "<1%" "no gnd"
status=0
for file in "${files[@]}"; do
  name=$(basename "$file" .yaml)
  data="$out/val-$name"
  if ! "$trellis" validate "$file" > "$out/val-$name.validate.log" 2>&1; then
    printf "%-28s FAIL validate: %s\n" "$name" "$(tail -1 "$out/val-$name.validate.log")"; status=1; continue
  fi
  rm -rf "$data"
  if ! "$trellis" generate --scene "$file" --count "$count" --seed 1 --out "$data" --threads 1 \
      > "$out/val-$name.generate.log" 2>&1; then
    printf "%-28s FAIL generate: %s\n" "$name" "$(tail -1 "$out/val-$name.generate.log")"; status=1; continue
  fi
  /usr/bin/python3 - "$data/manifest.jsonl" "$name" <<'PY'
import json, sys
rows = [json.loads(l)["points"] for l in open(sys.argv[1])]
classes = ["ground", "structure", "parallelepiped", "tree", "robot", "other"]
n = len(rows)
share = {c: [r[c] / r["returns"] if r["returns"] else 0.0 for r in rows] for c in classes}
mean = lambda xs: sum(xs) / len(xs)
print(f"{sys.argv[2]:<28} {'ok':<4} {mean([r['returns'] for r in rows]):8.0f} "
      + " ".join(f"{100 * mean(share[c]):6.1f}%" for c in classes)
      + f" {100 * min(share['structure']):7.1f}% {100 * sorted(share['structure'])[n // 2]:7.1f}%"
      f" {sum(s < 0.01 for s in share['structure']):5d}"
      f" {sum(r['ground'] == 0 for r in rows):6d}")
PY
done
echo "($count clouds per scene, seed 1, shares are means over clouds; clouds under $out/val-*/)"
exit $status
