#!/usr/bin/env bash
# Prints in-process generation throughput from Python (trellis.Generator, and the PyTorch stream
# over DataLoader workers) beside `trellis generate` on the same scene, clouds and seed: medians
# of interleaved runs. Usage: tools/bench-python.sh [--scene FILE] [--count N] [--repeats R] [--workers W]
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/src/trellis ] && [ -d build/python/trellis ] || { tools/install-deps.sh; tools/build.sh -DTRELLIS_PYTHON=ON; }
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
PYTHONPATH=build/python exec /usr/bin/python3 tools/bench-python.py --trellis build/src/trellis "$@"
