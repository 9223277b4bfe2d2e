#!/usr/bin/env bash
# Where improved loses structure: for each cloud of a Trellis dataset, which stage labels its
# missed structure points not-structure. The dataset is segmented a second time with the object
# test off (same config otherwise); a structure point that is negative there was lost to the
# coarse split or the flood (the near-ground band of the accepted plane, or terrain flooded from
# it), one positive there but negative in PRED was lost to the object test (5, 8, 9). `ground %`
# is the share of ground-class points among all points the split and flood call ground: 0 means
# the accepted plane was no ground at all (a face of the lattice, a deck, a platform).
#   tools/stage-losses.sh DATA PRED [CONFIG]     (PRED: trellis segment's output for DATA)
# e.g. tools/stage-losses.sh out/segment-scenes/validation__final__floodlight_mast-50-99 \
#        out/segment-scenes/pred-validation__final__floodlight_mast
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
[[ $# -ge 2 ]] || { echo "usage: tools/stage-losses.sh DATA PRED [CONFIG]" >&2; exit 2; }
data="$1" pred="$2" config="${3:-$root/segmenter/configs/improved.yaml}"
[[ -f "$config" ]] || config="$root/segmenter/configs/$config.yaml"
[[ -f "$config" ]] || { echo "stage-losses.sh: no config '$3'" >&2; exit 2; }
trellis="${TRELLIS:-$root/build/src/trellis}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
/usr/bin/python3 - "$config" "$tmp/noobj.yaml" <<'EOF'
import re, sys
text = open(sys.argv[1]).read()
text, n = re.subn(r"(?m)^(objects:\s*\n(?:[ \t]+#.*\n)*[ \t]+enabled:)\s*true", r"\1 false", text)
if n != 1:
    sys.exit(f"stage-losses.sh: {sys.argv[1]} has no 'objects: enabled: true' to turn off")
open(sys.argv[2], "w").write(text)
EOF
"$trellis" segment --config "$tmp/noobj.yaml" --in "$data" --out "$tmp/noobj" --threads 1 >/dev/null
/usr/bin/python3 - "$data" "$pred" "$tmp/noobj" "$root/tools" <<'EOF'
import glob, os, sys
import numpy as np
sys.path.insert(0, sys.argv[4])
from pcd_fields import read_pcd
data, pred, noobj = sys.argv[1:4]
clouds = data + "/clouds" if os.path.isdir(data + "/clouds") else data
print(f"{'cloud':>8} {'structure':>9} {'TP':>7} {'FN split/flood':>14} {'FN objects':>10} {'ground %':>8}")
total = np.zeros(4, dtype=np.int64)
for path in sorted(glob.glob(clouds + "/*.pcd")):
    name = os.path.basename(path)
    truth, kept, before = read_pcd(path), read_pcd(f"{pred}/clouds/{name}"), read_pcd(f"{noobj}/clouds/{name}")
    structure, returned = truth["label"] == 2, np.isfinite(truth["x"])
    out_before, out_after = before["label"] == 0, kept["label"] == 0
    grounded = returned & out_before
    row = np.array([structure.sum(), (structure & ~out_after).sum(), (structure & out_before).sum(),
                    (structure & ~out_before & out_after).sum()])
    total += row
    share = 100.0 * (truth["label"][grounded] == 1).mean() if grounded.any() else float("nan")
    print(f"{name[:-4]:>8} {row[0]:9d} {row[1]:7d} {row[2]:14d} {row[3]:10d} {share:8.1f}")
print(f"{'all':>8} {total[0]:9d} {total[1]:7d} {total[2]:14d} {total[3]:10d}")
EOF
