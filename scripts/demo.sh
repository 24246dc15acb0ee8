#!/usr/bin/env bash
# Installs what is missing, builds, and runs the headless pipeline on the shipped bunny.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/bootstrap.sh"
"$root/scripts/build.sh"
mkdir -p "$root/out"
"$root/build/app/suiboku-cli" lines "$root/models/bunny.ply" \
  -o "$root/out/bunny_lines.png" --svg "$root/out/bunny_lines.svg" --json "$root/out/bunny_lines.json"
"$root/build/app/suiboku-cli" render "$root/models/bunny.ply" -o "$root/out/bunny_shaded.png"
"$root/build/app/suiboku-cli" simplify "$root/out/bunny_lines.png" -o "$root/out/bunny_simplified.png" \
  --compare "$root/out/bunny_rough_vs_simplified.png"
"$root/build/app/suiboku-cli" paint "$root/models/bunny.ply" -o "$root/out/bunny.suiboku" \
  --preview "$root/out/bunny_strokes.png"
"$root/build/app/suiboku-cli" info "$root/out/bunny.suiboku"
"$root/build/app/suiboku-cli" preview "$root/out/bunny.suiboku" -o "$root/out/bunny_painting.png" \
  --svg "$root/out/bunny_painting.svg"
echo
echo "demo: bunny line drawing  -> $root/out/bunny_lines.png (vector: bunny_lines.svg, data: bunny_lines.json)"
echo "demo: bunny shaded render -> $root/out/bunny_shaded.png"
echo "demo: simplified drawing  -> $root/out/bunny_simplified.png (side by side: bunny_rough_vs_simplified.png)"
echo "demo: project (strokes)   -> $root/out/bunny.suiboku (picked strokes coloured: bunny_strokes.png)"
echo "demo: ink painting        -> $root/out/bunny_painting.png (vector, in mm: bunny_painting.svg)"
