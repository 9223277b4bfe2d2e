#!/usr/bin/env bash
# Configures (Release by default) and builds Trellis into ${BUILD_DIR:-build}. The configure
# output goes to BUILD_DIR/configure.log (shown only when configuring fails).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${BUILD_DIR:-build}"
mkdir -p "$build_dir"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" "$@" > "$build_dir/configure.log" 2>&1 \
  || { cat "$build_dir/configure.log"; exit 1; }
cmake --build "$build_dir" -j"$(nproc)"
