#!/usr/bin/env bash
# Prints, for the training scene, the median cost of a fresh draw (randomize + Embree commit, the
# shared terrain and tree meshes kept as instances) and of a full rebuild (read the file, build
# every mesh, draw, build every BVH). Goal: a fresh draw <= 5 ms.
# Usage: tools/bench-scene.sh [BUILD_DIR] [SCENE...]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
[ -x "$build/src/trellis" ] || { "$here/tools/install-deps.sh"; BUILD_DIR="$build" "$here/tools/build.sh"; }
shift || true
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=("$here/scenes/train_parallelepipeds.yaml")
for scene in "${scenes[@]}"; do
  "$build/src/trellis" scene bench "$scene" --repeats 200 --seed 1
done
