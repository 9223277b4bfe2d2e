#!/usr/bin/env bash
# How a segmenter config does across lattice scenes: generates --count fresh clouds of each scene,
# segments them (fast path unless --implementation says otherwise), evaluates, and prints per
# scene micro P R F1, FP, FN, the structure share of all returns, how many clouds have recall
# < 0.5 among the clouds whose structure is at least 1 % of their returns (from the evaluator's
# per_cloud.csv), false positives by class and the segmenter's p50 ms per cloud. Objects a scene
# marks `ambiguous: true` (scenes/README.md, "Labels"; segmenter/README.md, "Ambiguous cases")
# are scored as usual and also reported apart: "amb FP" = their points called structure, and
# "F1 -amb" = the micro F1 with their points left out of the scoring ("-" when the scene marks none).
# Usage: tools/segment-scenes.sh [--config NAME|FILE] [--implementation fast|reference]
#                                [--count N] [--seed S] [--threads T] [--out DIR]
#                                [--sensor FILE]   (sensors/..., from the repository root)
#                                [--scenes "a b ..."] [--suite validation|holdout|final|blind|unseen|fresh]
# --scenes takes scene names (pylon = scenes/pylon.yaml), paths to scene YAML files
# (scenes/validation/mast_square_x.yaml) and folders (every *.yaml directly inside, not
# recursive). --suite validation is every scene in scenes/validation/ (not its holdout/);
# --suite holdout is scenes/validation/holdout/ (see scenes/validation/README.md before using
# it); --suite final is scenes/validation/final/, the unseen set of the last session (now seen);
# --suite blind is scenes/validation/blind/, the unseen set of the first 2026-12-21 session (run
# once at its end, seen since); --suite unseen is scenes/validation/unseen/, the unseen set of the
# second 2026-12-21 session (run once at its end; scenes/validation/unseen/README.md); --suite fresh
# is scenes/validation/fresh/, the unseen set of the third 2026-12-21 session (run once at its end,
# seen since; scenes/validation/fresh/README.md).
# --scenes and --suite may be given together and repeated; the lists are joined.
# Defaults: improved, fast, 50 clouds, seed 99, all cores, out/segment-scenes,
# scenes eval_reticular truss_orthogonal truss_crossed pylon. TRELLIS=path picks the binary.
# A scene's clouds are reused from OUT/<scene>-<count>-<seed>/ when that set is complete and
# newer than the scene file.
# Example: TRELLIS=/tmp/stable/trellis tools/segment-scenes.sh --suite validation --count 5 --threads 1
set -euo pipefail
caller="$PWD"
cd "$(dirname "$0")/.."
root="$PWD"

config=improved implementation=fast count=50 seed=99 threads=0 out=out/segment-scenes sensor=""
words=()
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || { echo "segment-scenes.sh: $1 needs a value (see the header of $0)" >&2; exit 2; }
  case "$1" in
    --config) config="$2"; shift 2 ;;
    --implementation) implementation="$2"; shift 2 ;;
    --count) count="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --sensor) sensor="$2"; shift 2 ;;
    --scenes) read -r -a more <<< "$2"; words+=("${more[@]}"); shift 2 ;;
    --suite)
      case "$2" in
        validation) words+=("$root/scenes/validation") ;;
        holdout) words+=("$root/scenes/validation/holdout") ;;
        final) words+=("$root/scenes/validation/final") ;;
        blind) words+=("$root/scenes/validation/blind") ;;
        unseen) words+=("$root/scenes/validation/unseen") ;;
        fresh) words+=("$root/scenes/validation/fresh") ;;
        *) echo "segment-scenes.sh: unknown suite '$2' (validation, holdout, final, blind, unseen or fresh)" >&2; exit 2 ;;
      esac
      shift 2 ;;
    *) echo "segment-scenes.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
done
[ ${#words[@]} -gt 0 ] || words=(eval_reticular truss_orthogonal truss_crossed pylon)

# Resolve every word to scene files: a folder (its *.yaml), a file, or a name under scenes/.
# Relative paths are tried from the caller's folder first, then from the repository root.
files=()
for w in "${words[@]}"; do
  found=""
  case "$w" in /*) cands=("$w") ;; *) cands=("$caller/$w" "$root/$w") ;; esac
  for cand in "${cands[@]}"; do
    if [ -d "$cand" ] || [ -f "$cand" ]; then found="$cand"; break; fi
  done
  if [ -n "$found" ] && [ -d "$found" ]; then
    shopt -s nullglob
    yamls=("$found"/*.yaml)
    shopt -u nullglob
    [ ${#yamls[@]} -gt 0 ] || { echo "segment-scenes.sh: folder '$w' holds no *.yaml scene" >&2; exit 2; }
    for f in "${yamls[@]}"; do files+=("$f"); done
  elif [ -n "$found" ]; then
    files+=("$found")
  elif [ -f "scenes/$w.yaml" ]; then
    files+=("scenes/$w.yaml")
  else
    echo "segment-scenes.sh: no scene '$w' (not a file, not a folder, not scenes/$w.yaml)" >&2; exit 2
  fi
done

# A short unique key per file for the output folders: its path under scenes/ without .yaml,
# '/' as '__' (scenes/pylon.yaml -> pylon, scenes/validation/crane_jib.yaml -> validation__crane_jib).
keys=() labels=() paths=()
for f in "${files[@]}"; do
  abs=$(realpath "$f")
  rel=${abs#"$root"/}
  [ "$rel" != "$abs" ] || rel=$(basename "$abs")
  key=${rel#scenes/}
  key=${key%.yaml}
  key=${key//\//__}
  dup=0
  for k in "${keys[@]+"${keys[@]}"}"; do [ "$k" != "$key" ] || dup=1; done
  [ $dup -eq 0 ] || continue
  keys+=("$key") labels+=("${key##*__}") paths+=("$abs")
done

trellis="${TRELLIS:-build/src/trellis}"
[ -x "$trellis" ] || { tools/install-deps.sh; tools/build.sh; }

rows=""
mkdir -p "$out"
for i in "${!keys[@]}"; do
  key=${keys[$i]} label=${labels[$i]} file=${paths[$i]}
  echo "segment-scenes.sh: $((i + 1))/${#keys[@]} $label" >&2
  # Each sensor gets its own clouds (and predictions): the sensor's file stem tags the folders.
  [ -z "$sensor" ] || key="$key@$(basename "${sensor%.*}")"
  data="$out/$key-$count-$seed"
  if ! { [ -f "$data/manifest.jsonl" ] && [ "$(wc -l < "$data/manifest.jsonl")" -ge "$count" ] &&
         ! [ "$file" -nt "$data/manifest.jsonl" ]; }; then
    # --force: a scene file changed since remakes the folder (generate refuses to mix two datasets).
    "$trellis" generate --scene "$file" --count "$count" --seed "$seed" --out "$data" --force \
      ${sensor:+--sensor "$sensor"} --threads "$threads" > /dev/null 2> "$out/generate-$key.log" || { cat "$out/generate-$key.log" >&2; exit 1; }
  fi
  "$trellis" segment --config "$config" --implementation "$implementation" --in "$data" \
    --out "$out/pred-$key" --threads "$threads" > /dev/null
  "$trellis" evaluate --truth "$data" --pred "$out/pred-$key" --out "$out/eval-$key" > /dev/null
  rows+=$(PYTHONPATH="$root/tools" /usr/bin/python3 - "$out/eval-$key" "$label" "$data" "$out/pred-$key" <<'PY'
import csv, json, os, sys
folder, label, data, pred = sys.argv[1:5]
s = json.load(open(os.path.join(folder, "summary.json")))
m, t = s["micro"], s["timing"]["stages"]["total"]
fp = ", ".join(f"{c['class']} {c['false_positives']}" for c in s["false_positives_by_class"] if c["false_positives"])
# per_cloud.csv: cloud, points, points_with_return, tp, fp, tn, fn, precision, recall, ...
positives = returns = eligible = low = 0
with open(os.path.join(folder, "per_cloud.csv")) as f:
    for row in csv.DictReader(f):
        tp, fn, n = int(row["tp"]), int(row["fn"]), int(row["points_with_return"])
        positives += tp + fn
        returns += n
        if n and (tp + fn) >= 0.01 * n:
            eligible += 1
            low += tp / (tp + fn) < 0.5
f = lambda x: f"{x:.4f}" if isinstance(x, (int, float)) else "-"
share = f"{100 * positives / returns:.2f}%" if returns else "-"
# The marked objects' points (the manifest's ambiguous_instances per cloud, matched by the truth
# PCD's instance field), taken out of the confusion the evaluator summed.
amb_fp, f1_amb = "-", "-"
marked = {}
with open(os.path.join(data, "manifest.jsonl")) as lines:
    for line in lines:
        record = json.loads(line)
        if record.get("ambiguous_instances"):
            marked[next(iter(record["files"]))] = record["ambiguous_instances"]
if marked:
    import numpy as np
    from pcd_fields import read_pcd
    tp, fp_, fn = m["tp"], m["fp"], m["fn"]
    out_fp = 0
    for cloud, ids in marked.items():
        truth = read_pcd(os.path.join(data, cloud))
        said = read_pcd(os.path.join(pred, cloud))["label"] != 0
        amb = np.isfinite(truth["x"]) & np.isin(truth["instance"], ids)
        positive = truth["label"] == 2  # structure, the only positive class (dataset.yaml)
        tp -= int((amb & positive & said).sum())
        out_fp += int((amb & ~positive & said).sum())
        fn -= int((amb & positive & ~said).sum())
    fp_ -= out_fp
    amb_fp = str(out_fp)
    f1_amb = f(2 * tp / (2 * tp + fp_ + fn)) if tp + fp_ + fn else "-"
print("\t".join([label, f(m.get("precision")), f(m.get("recall")), f(m.get("f1")), f1_amb, str(m["fp"]), str(m["fn"]),
                 amb_fp, share, f"{low}/{eligible}", fp or "-", f"{t['p50_ms']:.1f}"]))
PY
)$'\n'
done
# One aligned table: the scene and FP-by-class columns left-aligned, the others right-aligned.
printf "%s" "$rows" | /usr/bin/python3 -c '
import sys
head = ["scene", "P", "R", "F1", "F1 -amb", "FP", "FN", "amb FP", "str %", "R<0.5", "false positives by class", "p50 ms"]
rows = [head] + [l.rstrip("\n").split("\t") for l in sys.stdin if l.strip()]
w = [max(len(r[i]) for r in rows) for i in range(len(head))]
left = {0, 10}
for r in rows:
    print(" ".join(c.ljust(w[i]) if i in left else c.rjust(w[i]) for i, c in enumerate(r)).rstrip())
'
echo "($count clouds per scene, seed $seed, config $config, $implementation, sensor ${sensor:-the scene default}; str % = structure share of all"
echo " returns; R<0.5 = clouds with recall < 0.5 / clouds whose structure is >= 1 % of their returns;"
echo " amb FP, F1 -amb = false positives on objects the scene marks ambiguous, and F1 without their points;"
echo " reports under $out/eval-*/)"
