#!/usr/bin/env bash
# Writes meshes/oak.ply and meshes/pine.ply: Trellis's procedural trees (src/scene/TreeMesh.cpp,
# shape variant 0) exported by `trellis scene export`, so the shipped tree meshes are made here,
# not downloaded. Faces carry label 4 (tree) and part 5 trunk / 6 branch / 7 foliage.
# Usage: tools/make-tree-meshes.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
[ -x "$build/src/trellis" ] || { "$here/tools/install-deps.sh"; BUILD_DIR="$build" "$here/tools/build.sh"; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for species in oak pine; do
  cat > "$work/$species.yaml" <<YAML
name: $species
objects:
  - type: trees
    species: $species
    variants: 1
    count: 1
    position: [0, 0, 0]
    yaw_deg: 0
sensor:
  region: {min: [20, 0, 1], max: [20, 0, 1]}
YAML
  "$build/src/trellis" scene export "$work/$species.yaml" --out "$here/meshes/$species.ply"
done
