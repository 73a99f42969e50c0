#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main jobs on embedded default data:
#  1. `hsig signature`: the paper's 5-D example (torus r = 0.8, R_T = 1.6 against omega(1), omega(2), omega'(1));
#  2. `hsig plan`: the 10 best homology classes on the embedded 200 x 200 two-obstacle map, written to
#     out/plan.json and out/plan.svg.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)" --target hsig
./build/hsig signature
mkdir -p out
./build/hsig plan --classes 10 --json out/plan.json --svg out/plan.svg
echo "wrote out/plan.json and out/plan.svg"
