#!/usr/bin/env bash
# Installs what is missing, builds (Release, warnings on) and runs the whole test suite with CTest.
# HSIG_SANITIZE=1 builds with AddressSanitizer + UBSan into build-asan/ instead.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
if [ "${HSIG_SANITIZE:-0}" = 1 ]; then
  dir=build-asan
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHSIG_SANITIZE=ON -DHSIG_BUILD_BENCH=OFF
else
  dir=build
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$dir" -j"$(nproc)"
ctest --test-dir "$dir" --output-on-failure -j"$(nproc)"
