#!/usr/bin/env bash
# Checks the library layers and the installed package, as a user of each library would meet them:
#  1. the include graph runs down the layers (scripts/check-includes.sh);
#  2. each library configures alone with the libraries below it, with the packages it must not need disabled
#     (the kernel alone finds no libpng, yaml-cpp, nlohmann-json or CLI11);
#  3. the build in BUILD_DIR (default build/) installs to a temporary prefix, and examples/ — a standalone CMake
#     project using find_package(hsig) — builds and runs against it, once with the kernel component alone and
#     the other packages disabled, once with every component.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
scripts/check-includes.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
disable() { for p in "$@"; do printf ' -DCMAKE_DISABLE_FIND_PACKAGE_%s=TRUE' "$p"; done; }
alone() {
  local libs=$1
  shift
  # shellcheck disable=SC2046
  if ! cmake -S . -B "$work/alone" -DHSIG_LIBRARIES="$libs" -DHSIG_BUILD_TOOLS=OFF -DHSIG_BUILD_TESTS=OFF \
       -DHSIG_BUILD_BENCH=OFF $(disable "$@") > "$work/alone.log" 2>&1; then
    cat "$work/alone.log"
    echo "check-package: the libraries '$libs' do not configure without $*"
    exit 1
  fi
  rm -rf "$work/alone"
  echo "configures alone: $libs (without $*)"
}
alone "kernel" PNG yaml-cpp nlohmann_json CLI11 GTest benchmark assimp octomap
alone "kernel;search" PNG yaml-cpp nlohmann_json CLI11 GTest benchmark assimp octomap
alone "kernel;io" CLI11 GTest benchmark
alone "kernel;topology" PNG yaml-cpp nlohmann_json CLI11 GTest benchmark assimp octomap

cmake --install "$build" --prefix "$work/prefix" > /dev/null
# shellcheck disable=SC2046
cmake -S examples -B "$work/kernel-only" -DCMAKE_PREFIX_PATH="$work/prefix" -DHSIG_EXAMPLES_KERNEL_ONLY=ON --no-warn-unused-cli \
  $(disable PNG yaml-cpp nlohmann_json CLI11) > /dev/null
cmake --build "$work/kernel-only" -j"$(nproc)" > /dev/null
ctest --test-dir "$work/kernel-only" --output-on-failure
cmake -S examples -B "$work/examples" -DCMAKE_PREFIX_PATH="$work/prefix" > /dev/null
cmake --build "$work/examples" -j"$(nproc)" > /dev/null
# io's format modules from the install (HSIG_MODULE_DIR alone is searched when set), not from the build tree.
for m in assimp octomap graph; do
  if [[ ! -f "$work/prefix/lib/hsig/libhsig_io_$m.so" ]]; then
    echo "check-package: the install has no lib/hsig/libhsig_io_$m.so"
    exit 1
  fi
done
HSIG_MODULE_DIR="$work/prefix/lib/hsig" ctest --test-dir "$work/examples" --output-on-failure
echo "check-package: installed package and examples OK"
