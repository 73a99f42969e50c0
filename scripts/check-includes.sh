#!/usr/bin/env bash
# Fails when an include runs up the layers, or into another library's internals.  Layers (docs/design.md §8):
#   kernel <- io;   kernel <- topology;   kernel <- search;   tasks (tools/tasks) on all four;   the hsig command (tools/cli)
#   on tasks.  Each folder may include its own library's headers and those of the libraries listed for it;
#   `detail/` headers are internal to their library.  Usage: scripts/check-includes.sh [ROOT]
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
# folder -> "its library; the libraries it may include"
folders=(kernel io topology search tools/tasks tools/cli)
declare -A own=([kernel]=kernel [io]=io [topology]=topology [search]=search [tools/tasks]=tasks [tools/cli]=cli)
declare -A allowed=(
  [kernel]="kernel"
  [io]="kernel io"
  [topology]="kernel topology"
  [search]="kernel search"
  [tools/tasks]="kernel io topology search tasks"
  [tools/cli]="tasks"
)
status=0
for folder in "${folders[@]}"; do
  [ -d "$root/$folder" ] || continue
  while IFS= read -r line; do
    file=${line%%:*}
    rest=${line#*:}
    lineno=${rest%%:*}
    target=$(sed -E 's/.*#include [<"]hsig\/([a-z_]+)\/.*/\1/' <<<"$rest")
    header=$(sed -E 's/.*#include [<"](hsig\/[^>"]+)[>"].*/\1/' <<<"$rest")
    if ! grep -qw "$target" <<<"${allowed[$folder]}"; then
      echo "layer violation: ${file#$root/}:$lineno includes $header ($folder may include: ${allowed[$folder]})"
      status=1
    elif [[ "$header" == */detail/* && "$target" != "${own[$folder]}" ]]; then
      echo "internal header: ${file#$root/}:$lineno includes $header (detail/ headers are private to $target)"
      status=1
    fi
  done < <(grep -rnE '#include [<"]hsig/' "$root/$folder" --include=*.hpp --include=*.cpp || true)
done
[ $status -eq 0 ] && echo "include graph: every include runs down the layers"
exit $status
