#!/usr/bin/env bash
# Regenerates docs/calibration.md's pictures: the whole calibration round trip on dobot-sim with a
# brush the default calibration does not know (tip 3 mm high, paper tilted 1°, a saturating
# width curve) — probe, test sheet, phone photo, measure:
#   docs/images/calibration_photo_marks.jpg   the photo with the detected registration marks
#   docs/images/calibration_measured_fit.png  the measured widths, the fit and the monotone table
# and prints what `calibrate probe` and `calibrate measure` printed. Never builds: run
# scripts/build.sh first.
#   scripts/make_calibration_figures.sh [SUIBOKU-CLI]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/figures_setup.sh" "$@"
needs_dobot_sim
cat >"$tmp/brush.json" <<'JSON'
{"suiboku_brush": 1,
 "width_table": [[0, 0.5], [2, 1.9], [4, 3.3], [8, 6.0], [12, 8.4], [16, 10.2], [20, 11.2], [24, 11.6]],
 "tip_mm": 3.0,
 "paper": {"z_mm": -20.0, "tilt_x_deg": 1.0}}
JSON
# The user's answers at the probe prompt: onto each corner until the tip touches, down in 0.5 mm
# steps onto the centre until it touches, onto each stone's ink (where a user would see it).
/usr/bin/python3 - >"$tmp/probe.txt" <<'PY'
import math
touch = lambda x: -20.0 + 3.0 + math.tan(math.radians(1.0)) * (x - 230.0)
for x, y in [(180, -60), (280, -60), (280, 60), (180, 60)]:
    print(f"goto {x} {y} {touch(x) + 5:.3f}\ngoto {x} {y} {touch(x):.3f}\ncorner\njog z 5")
z = touch(230) + 2.6
print(f"goto 230 0 {z:.3f}")
while z > touch(230):
    print("down"); z -= 0.5
print("tip\njog z 10")
print("goto 205 110 -5\ngoto 205 110 -15\nlight\njog z 10")
print("goto 255 110 -5\ngoto 255 110 -15\nthick\njog z 10\ndone")
PY
start_sim() {
  "$sim" --brush "$tmp/brush.json" --time-scale 20 --link "$tmp/port" "$@" >"$tmp/sim.out" &
  sim_pid=$!
  for _ in $(seq 100); do [[ -s $tmp/sim.out ]] && break; sleep 0.1; done
}
stop_sim() { kill -TERM "$sim_pid"; wait "$sim_pid" || true; sim_pid=; }
start_sim --photo "$tmp/photo.jpg"
"$cli" calibrate probe --port "$tmp/port" --script "$tmp/probe.txt" -o "$tmp/probed.json" | grep -v "^>" || true
"$cli" calibrate sheet --port "$tmp/port" --calibration "$tmp/probed.json" -o "$tmp/sheet.json"
stop_sim
"$cli" calibrate measure "$tmp/photo.jpg" --sheet "$tmp/sheet.json" -o "$tmp/calibration.json" \
  --plot "$images/calibration_measured_fit.png" --marks "$tmp/marks.png"
# The marks picture at a width a page shows.
/usr/bin/python3 - "$tmp/marks.png" "$images/calibration_photo_marks.jpg" <<'PY'
import sys, cv2
img = cv2.imread(sys.argv[1])
s = 1200 / max(img.shape[:2])
cv2.imwrite(sys.argv[2], cv2.resize(img, None, fx=s, fy=s, interpolation=cv2.INTER_AREA) if s < 1 else img, [cv2.IMWRITE_JPEG_QUALITY, 85])
PY
echo "wrote $images/calibration_photo_marks.jpg, $images/calibration_measured_fit.png"
