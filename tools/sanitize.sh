#!/usr/bin/env bash
# Builds the whole suite with AddressSanitizer + UndefinedBehaviorSanitizer (clang, -O1 -g, every
# finding fatal) into ${BUILD_DIR:-build-sanitize} and runs it; leaks are reported (detect_leaks=1).
# The same build holds the libFuzzer targets (tools/fuzz.sh), so one sanitized build serves both.
#   tools/sanitize.sh                   build everything, run the CTest suite
#   SANITIZE_TARGETS="fuzz_pcd" SANITIZE_TEST=0 tools/sanitize.sh    build only those targets
# ccache is used when it is installed (optional).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
build_dir="${BUILD_DIR:-build-sanitize}"
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all"
# Coverage hooks for libFuzzer in every library; inert outside the fuzz targets.
flags="$flags -fsanitize=fuzzer-no-link"
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
mkdir -p "$build_dir"
# Without the Python package: an ASan-built extension cannot load into Debian's uninstrumented
# python3 (its tests run in the normal build).
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DTRELLIS_FUZZ=ON -DTRELLIS_PYTHON=OFF "${launcher[@]}" > "$build_dir/configure.log" 2>&1 \
  || { cat "$build_dir/configure.log"; exit 1; }
targets=()
for t in ${SANITIZE_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build_dir" -j"$(nproc)" "${targets[@]}"
[ "${SANITIZE_TEST:-1}" = 0 ] && exit 0

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tools/sanitize.supp"
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"
