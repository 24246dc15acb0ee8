#!/usr/bin/env bash
# The figures and tables (docs/brush-lag.md), on dobot-sim with a hidden brush that bends:
# its contact trails the handle by 0.6 mm at the touch plane to 3.0 mm at 16 mm down (not a line,
# which is all the planner's model can be), its hairs swinging round over one lag, a droplet tail.
# The widths are the default calibration's, so only the lag is unknown to the planner.
#   1. calibrate sheet --lag on that arm, its phone photo, calibrate measure → the calibration
#   2. experiment turning-points: the paper's Tables II–IV (raw, plain, sdm, led)
#      → docs/images/turning_points.png and the tables on stdout
#   3. the bunny's default painting: experiment deviation (led and not) →
#      docs/images/lag_bunny_paper.png (the arm's paper, led), lag_bunny_physical.png (the physical
#      preview), lag_bunny_not_led.png (the physical preview not led)
# Never builds: run scripts/build.sh first.
#   scripts/make_brush_lag_figures.sh [SUIBOKU-CLI]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/figures_setup.sh" "$@"
needs_dobot_sim
cat >"$tmp/brush.json" <<'JSON'
{"suiboku_brush": 1,
 "width_table": [[0, 0.68], [18, 15.96]],
 "lag": {"table": [[0, 0.6], [4, 1.4], [10, 2.4], [16, 3.0], [24, 3.3]],
         "relax_ratio": 1.0, "droplet_tail": 0.6}}
JSON
"$sim" --brush "$tmp/brush.json" --time-scale 20 --link "$tmp/port" --photo "$tmp/photo.jpg" \
  >"$tmp/sim.out" &
sim_pid=$!
for _ in $(seq 100); do [[ -s $tmp/sim.out ]] && break; sleep 0.1; done
"$cli" calibrate sheet --lag --port "$tmp/port" -o "$tmp/sheet.json"
kill -TERM "$sim_pid"
wait "$sim_pid" || true
sim_pid=
echo "== calibrate measure"
"$cli" calibrate measure "$tmp/photo.jpg" --sheet "$tmp/sheet.json" -o "$tmp/calibration.json" \
  --plot "$tmp/fit.png" | grep -E "lag|relax" || true
echo "== experiment turning-points"
"$cli" experiment turning-points --brush "$tmp/brush.json" --calibration "$tmp/calibration.json" \
  --paper "$images/turning_points.png"
echo "== experiment deviation (the bunny's painting, front view)"
"$cli" paint "$root/models/bunny.ply" --azimuth 0 --elevation 0 -o "$tmp/bunny.suiboku" >/dev/null
"$cli" experiment deviation "$tmp/bunny.suiboku" --brush "$tmp/brush.json" \
  --calibration "$tmp/calibration.json" --paper "$images/lag_bunny_paper.png" \
  --physical "$images/lag_bunny_physical.png"
"$cli" preview "$tmp/bunny.suiboku" --physical --no-lead --calibration "$tmp/calibration.json" \
  -o "$images/lag_bunny_not_led.png" >/dev/null
echo "wrote $images/turning_points.png, lag_bunny_paper.png, lag_bunny_physical.png," \
  "lag_bunny_not_led.png"
