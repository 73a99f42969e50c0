#!/usr/bin/env bash
# Builds the API reference with Doxygen (docs/Doxyfile) into a temporary folder and fails on any warning: every
# public declaration documented, no broken references.  Usage: scripts/check-docs.sh [ROOT]
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
{ cat docs/Doxyfile; echo "OUTPUT_DIRECTORY = $out"; echo "WARN_LOGFILE = $out/warnings.txt"; } | doxygen - > /dev/null
if [ -s "$out/warnings.txt" ]; then
  sed "s|$root/||" "$out/warnings.txt"
  echo "check-docs: $(wc -l < "$out/warnings.txt") Doxygen warnings"
  exit 1
fi
echo "check-docs: the API reference builds without warnings"
