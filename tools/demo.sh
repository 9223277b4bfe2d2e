#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the main job on the bundled default: installs what
# is missing, builds, generates labelled OS1-128 clouds of the paper's evaluation scene, segments
# them with the improved and the paper's hybrid configuration, and prints the evaluation summaries.
# Usage: tools/demo.sh            (COUNT=N clouds, default 10; OUT=folder, default out/demo)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
tools/build.sh
out="${OUT:-out/demo}"
trellis=build/src/trellis
rm -rf "$out"
"$trellis" generate --scene scenes/eval_reticular.yaml --count "${COUNT:-10}" --seed 1 --out "$out/eval"
for config in hybrid improved; do
  "$trellis" segment --config "segmenter/configs/$config.yaml" --in "$out/eval" --out "$out/pred-$config"
  "$trellis" evaluate --truth "$out/eval" --pred "$out/pred-$config" --out "$out/report-$config"
done
echo "open $out/report-improved/report.html for charts and pictures of the clouds"
