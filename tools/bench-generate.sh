#!/usr/bin/env bash
# Prints clouds/s of a dataset run on 2 threads for the training and evaluation scenes (fresh
# scene draw per cloud), peak memory, and in the same run the floor: the same scans plus PCD
# writing alone. Usage: tools/bench-generate.sh [--count N] [--threads T] [--scene FILE ...]
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/src/trellis ] || { tools/install-deps.sh; tools/build.sh; }
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
build/src/trellis bench generate "$@"
