#!/usr/bin/env bash
# Installs the Debian 12 packages hsig builds, tests and benchmarks with (skips what is already there).
# What each is for: README.md, "Dependencies".
set -euo pipefail
packages=(build-essential cmake
          libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libboost-graph-dev libgsl-dev
          nlohmann-json3-dev libpng-dev libexpat1-dev libyaml-cpp-dev libphat-dev libgudhi-dev libassimp-dev
          libcli11-dev libgtest-dev libbenchmark-dev liboctomap-dev
          python3 python3-jsonschema doxygen)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
