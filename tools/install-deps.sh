#!/usr/bin/env bash
# Installs every Debian 12 package Trellis builds, tests or demos with; a no-op when all are there.
# Usage: tools/install-deps.sh        (run as root, or with sudo available)
set -euo pipefail

packages=(
  cmake make g++ pkg-config
  libembree-dev libeigen3-dev libassimp-dev liburdfdom-dev libpcl-dev libyaml-cpp-dev
  libgtest-dev libtbb-dev libcli11-dev libpng-dev libssl-dev
  # Checks and viewers: Open3D reads our PCDs in a test, PyYAML reads the SemanticKITTI configs
  # in a test, Chromium renders the HTML report, CloudCompare (headless under xvfb) loads our
  # PLY files in tools/cloudcompare-check.sh.
  python3 python3-numpy python3-open3d python3-yaml pcl-tools chromium cloudcompare xvfb xauth
  # The Python package (src/python/): pybind11 bindings, its pytest tests, the PyTorch stream.
  python3-dev pybind11-dev python3-pybind11 python3-pytest python3-torch
  # tools/bench-segment-instructions.sh counts instructions with callgrind.
  valgrind
  # Sanitizers and fuzzing (tools/sanitize.sh, tools/fuzz.sh): clang with its runtimes (ASan,
  # UBSan, libFuzzer) and llvm-symbolizer for readable reports.
  clang-14 libclang-rt-14-dev llvm-14
  # The Slurm self-test runs a one-node cluster.
  slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
