#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a tested build: installs what is missing, builds
# with warnings as errors and the Python package (so its pytest tests run, or the configure says
# what is missing), runs the whole CTest suite.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
tools/build.sh -DTRELLIS_WARNINGS_AS_ERRORS=ON -DTRELLIS_PYTHON=ON
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j"$(nproc)"
