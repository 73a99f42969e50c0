#!/usr/bin/env bash
# Runs the commands of docs/tutorial.md on the shipped data and renders their pictures into docs/tutorial/ (SVG to
# PNG with rsvg-convert, Debian librsvg2-bin; the 3-D view of a scene by scripts/scene-view.py).
# Usage: scripts/make-tutorial.sh [HSIG]   (default build/hsig)
set -euo pipefail
cd "$(dirname "$0")/.."
hsig=${1:-build/hsig}
command -v rsvg-convert > /dev/null || { echo "make-tutorial.sh: needs rsvg-convert (apt-get install librsvg2-bin)"; exit 2; }
out=docs/tutorial
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
# 1. A mesh, its skeleton, ten classes of paths around it.
"$hsig" skeleton data/formats/torus.off --json "$work/torus-skeleton.json" --ply "$work/torus-skeleton.ply" \
  > "$work/torus-report.json"
"$hsig" plan --obstacles data/formats/torus.off --workspace -4,-4,-2,4,4,2 --start -3.5,0,0 --goal 0,0,0 -k 10 \
  --json "$work/torus.json" --svg "$work/torus.svg" --scene "$work/torus-scene.ply"
python3 scripts/scene-view.py "$work/torus-scene.ply" "$work/torus-3d.svg"
rsvg-convert -w 800 "$work/torus-3d.svg" -o "$out/torus-3d.png"
rsvg-convert -w 700 "$work/torus.svg" -o "$out/torus-xy.png"
# 2. A MovingAI map: ten classes between two cells, then a scenario batch.
"$hsig" plan --map data/external/movingai/den312d.map --start 10,10 --goal 60,60 -k 10 --crop \
  --svg "$work/den312d.svg" --json "$work/den312d.json"
"$hsig" plan --map data/external/movingai/den312d.map --scen data/external/movingai/den312d.map.scen \
  --scenarios ::10 --classes 1,10 --csv "$work/den312d-batch.csv" --plot "$work/den312d-batch.svg" \
  --json "$work/den312d-batch.json"
rsvg-convert -w 700 "$work/den312d.svg" -o "$out/den312d.png"
rsvg-convert -w 700 "$work/den312d-batch.svg" -o "$out/den312d-batch.png"
echo "make-tutorial.sh: pictures in $out/"
