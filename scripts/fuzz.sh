#!/usr/bin/env bash
# Fuzzes every reader with libFuzzer (clang from Debian): builds the targets of fuzz/ into build-fuzz/ (clang++,
# coverage, ASan + UBSan), then runs each for SECONDS (default 60) from its seed corpus in data/fuzz/<target>/ with
# the dictionary in fuzz/dict/ where there is one.  Inputs that crash, time out or exhaust memory are copied into
# data/fuzz/<target>/ as regression inputs (run by CTest: tests/test_fuzz_regressions.cpp).
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(chain_json obj ply bcc certificate pgm png ros_yaml movingai scen grid_json time_json graphml graphviz mesh_soup options)
command -v clang++ > /dev/null || { echo "fuzz.sh: needs clang++ (Debian: apt-get install clang libclang-rt-14-dev)"; exit 2; }
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHSIG_BUILD_FUZZERS=ON \
  -DHSIG_BUILD_TESTS=OFF -DHSIG_BUILD_BENCH=OFF -DHSIG_BUILD_TOOLS=OFF > /dev/null
cmake --build build-fuzz -j"$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}") > /dev/null
status=0
for t in "${targets[@]}"; do
  work=$(mktemp -d)
  cp data/fuzz/"$t"/* "$work"/ 2>/dev/null || true
  dict=()
  [ -f fuzz/dict/"$t".dict ] && dict=(-dict=fuzz/dict/"$t".dict)
  echo "== $t: ${seconds}s"
  # A single allocation beyond the documented limits (2^31 cells) is a finding; ASan's quarantine is kept small so
  # that freed buffers do not count as a leak of memory.
  if ! ASAN_OPTIONS=quarantine_size_mb=64:detect_leaks=1 ./build-fuzz/fuzz/fuzz_"$t" "$work" "${dict[@]}" \
       -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -malloc_limit_mb=2200 -max_len=65536 \
       -artifact_prefix="$work/artifact-" -print_final_stats=1 2> "$work/log"; then
    status=1
    tail -30 "$work/log"
  else
    grep -E "stat::number_of_executed_units|cov:" "$work/log" | tail -2
  fi
  for a in "$work"/artifact-*; do
    [ -e "$a" ] || continue
    dest=data/fuzz/"$t"/regression-$(basename "$a" | sed 's/^artifact-//')
    cp "$a" "$dest"
    echo "fuzz.sh: $t found $(basename "$a"): kept as $dest"
  done
  rm -rf "$work"
done
exit $status
