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
# The robot: plan the painting, then draw it on the simulated Dobot, ten times faster than real time.
"$root/build/app/suiboku-cli" plan "$root/out/bunny.suiboku" -o "$root/out/bunny_program.json" \
  --preview "$root/out/bunny_on_sheet.png"
sim_out=$(mktemp)
"$root/build/app/dobot-sim" --time-scale 10 --trace "$root/out/bunny_sim_trace.json" \
  --paper "$root/out/bunny_sim_paper.png" >"$sim_out" &
sim_pid=$!
trap 'kill $sim_pid 2>/dev/null || true; rm -f "$sim_out"' EXIT
for _ in $(seq 50); do [[ -s $sim_out ]] && break; sleep 0.1; done
port=$(head -n 1 "$sim_out")
"$root/build/app/suiboku-cli" draw "$root/out/bunny.suiboku" --port "$port" \
  --journal "$root/out/bunny_draw.journal"
kill -TERM "$sim_pid"
wait "$sim_pid" || true
echo
echo "demo: bunny line drawing  -> $root/out/bunny_lines.png (vector: bunny_lines.svg, data: bunny_lines.json)"
echo "demo: bunny shaded render -> $root/out/bunny_shaded.png"
echo "demo: simplified drawing  -> $root/out/bunny_simplified.png (side by side: bunny_rough_vs_simplified.png)"
echo "demo: project (strokes)   -> $root/out/bunny.suiboku (picked strokes coloured: bunny_strokes.png)"
echo "demo: ink painting        -> $root/out/bunny_painting.png (vector, in mm: bunny_painting.svg)"
echo "demo: robot program       -> $root/out/bunny_program.json (drawn on dobot-sim; its trace: bunny_sim_trace.json)"
echo "demo: simulated paper     -> $root/out/bunny_sim_paper.png (the digital painting on the same sheet: bunny_on_sheet.png)"
