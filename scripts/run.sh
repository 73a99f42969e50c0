#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job on embedded default data: `hsig signature` on the
# paper's 5-D example (torus r = 0.8, R_T = 1.6 against the spheres omega(1), omega(2), omega'(1)).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)" --target hsig
./build/hsig signature
