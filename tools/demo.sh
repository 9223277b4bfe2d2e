#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the main job on the bundled default: installs what
# is missing, builds, and generates a handful of labelled clouds of the paper's evaluation scene.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
tools/build.sh
out="${OUT:-out/demo}"
rm -rf "$out"
build/src/trellis generate --scene scenes/eval_reticular.yaml --count "${COUNT:-5}" --seed 1 --out "$out/eval"
