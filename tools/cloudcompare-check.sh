#!/usr/bin/env bash
# Checks that Debian's CloudCompare loads what `trellis export` and `trellis scene export` write,
# with every field: it opens each PLY headless (xvfb), saves it as ASCII with a header, and prints
# that header (the scalar fields CloudCompare kept) and the number of points.
# Usage: tools/cloudcompare-check.sh [OUT_FOLDER]     (default out/cloudcompare-check)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
trellis="${TRELLIS:-build/src/trellis}"
out="${1:-out/cloudcompare-check}"
rm -rf "$out" && mkdir -p "$out"
"$trellis" generate --scene scenes/eval_reticular.yaml --count 1 --seed 1 --out "$out/dataset" > /dev/null
"$trellis" export "$out/dataset/clouds/000000.pcd" --out "$out/cloud.ply"
"$trellis" scene export scenes/eval_reticular.yaml --seed 1 --out "$out/scene.ply" > /dev/null
(
  cd "$out"
  xvfb-run -a CloudCompare -SILENT -O cloud.ply -C_EXPORT_FMT ASC -ADD_HEADER -SAVE_CLOUDS > cloud.log 2>&1
  # A mesh: its vertices (where the labels are, CloudCompare loads no face properties) as a cloud.
  xvfb-run -a CloudCompare -SILENT -O scene.ply -EXTRACT_VERTICES -C_EXPORT_FMT ASC -ADD_HEADER -SAVE_CLOUDS > scene.log 2>&1
  for asc in cloud_*.asc scene.vertices_*.asc; do
    echo "${asc%%_20*}: $(head -1 "$asc"), $(($(wc -l < "$asc") - 1)) points"
  done
)
