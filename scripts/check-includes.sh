#!/usr/bin/env bash
# Fails when an include runs up the layers, or into another library's internals.  Layers (DESIGN.md §8):
#   kernel  <- io <- topology;   kernel <- search;   tools (the tasks library and the hsig command) on top.
# A library may include its own headers and those of the libraries it is allowed; `detail/` headers are
# internal to their library.  Usage: scripts/check-includes.sh [ROOT]
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
declare -A allowed=(
  [kernel]="kernel"
  [io]="kernel io"
  [topology]="kernel io topology"
  [search]="kernel search"
  [tools]="kernel io topology search tasks"
)
status=0
for lib in kernel io topology search tools; do
  [ -d "$root/$lib" ] || continue
  own=$lib
  [ "$lib" = tools ] && own=tasks
  while IFS= read -r line; do
    file=${line%%:*}
    rest=${line#*:}
    lineno=${rest%%:*}
    target=$(sed -E 's/.*#include [<"]hsig\/([a-z_]+)\/.*/\1/' <<<"$rest")
    header=$(sed -E 's/.*#include [<"](hsig\/[^>"]+)[>"].*/\1/' <<<"$rest")
    if ! grep -qw "$target" <<<"${allowed[$lib]}"; then
      echo "layer violation: ${file#$root/}:$lineno includes $header ($lib may include: ${allowed[$lib]})"
      status=1
    elif [[ "$header" == */detail/* && "$target" != "$own" ]]; then
      echo "internal header: ${file#$root/}:$lineno includes $header (detail/ headers are private to $target)"
      status=1
    fi
  done < <(grep -rnE '#include [<"]hsig/' "$root/$lib" --include=*.hpp --include=*.cpp || true)
done
[ $status -eq 0 ] && echo "include graph: every include runs down the layers"
exit $status
