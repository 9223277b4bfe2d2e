#!/usr/bin/env bash
# Prints ms per 512x128 scan and Mrays/s of the full OS1-128 model, for the ~1M-triangle terrain
# scene and the evaluation scene, and in the same run the bare rtcIntersect1 loop over the same
# rays (the floor). Medians; run on an idle machine for absolute figures, the ratio is robust.
# Usage: tools/bench-scan.sh [--repeats N] [--threads T] [--scene FILE ...]
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/src/trellis ] || { tools/install-deps.sh; tools/build.sh; }
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
build/src/trellis bench scan "$@"
