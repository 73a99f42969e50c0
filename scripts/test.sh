#!/usr/bin/env bash
# Installs what is missing, then builds and runs the whole test suite:
#  1. Release build (warnings on), every CTest test (GoogleTest suite, schema checks, the include graph, the
#     compile-time Space check);
#  2. the layers and the installed package: each library configured alone, `cmake --install`, examples/ built
#     and run against the install (scripts/check-package.sh);
#  3. the test suite again under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/).
# HSIG_SANITIZE=0 skips step 3 (for a quick local run; CI runs all three).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"
scripts/check-package.sh build
if [ "${HSIG_SANITIZE:-1}" != 0 ]; then
  # -O1: sanitizer builds need no more, and compile much faster than -O2.
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DHSIG_SANITIZE=ON \
    -DHSIG_BUILD_BENCH=OFF
  cmake --build build-asan -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs"
fi
echo "all tests passed"
