#!/usr/bin/env bash
# Regenerates docs/images/sim_paper_vs_preview.png: the bunny as dobot-sim's arm painted it beside
# the digital painting on the same calibrated sheet at the same dpi, with their ink-mask IoU.
# Never builds: run scripts/build.sh first.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=$root/build/app
[[ -x $bin/suiboku-cli && -x $bin/dobot-sim ]] || { echo "make_sim_figures.sh: build first (scripts/build.sh)" >&2; exit 1; }
tmp=$(mktemp -d)
sim_pid=
trap '[[ -n $sim_pid ]] && kill $sim_pid 2>/dev/null; rm -rf "$tmp"' EXIT
"$bin/suiboku-cli" paint "$root/models/bunny.ply" --azimuth 0 --elevation 0 -o "$tmp/bunny.suiboku" \
  >/dev/null
"$bin/suiboku-cli" plan "$tmp/bunny.suiboku" -o "$tmp/program.json" --preview "$tmp/preview.png" --dpi 200 >/dev/null
"$bin/dobot-sim" --time-scale 20 --paper "$tmp/paper.png" --dpi 200 --link "$tmp/port" >"$tmp/sim.out" &
sim_pid=$!
for _ in $(seq 50); do [[ -s $tmp/sim.out ]] && break; sleep 0.1; done
"$bin/suiboku-cli" draw "$tmp/program.json" --port "$tmp/port" --journal "$tmp/journal" 2>/dev/null
kill -TERM "$sim_pid"; wait "$sim_pid" || true; sim_pid=
/usr/bin/python3 - "$tmp/paper.png" "$tmp/preview.png" "$root/docs/images/sim_paper_vs_preview.png" <<'PY'
import sys, cv2, numpy as np
sim, dig = cv2.imread(sys.argv[1]), cv2.imread(sys.argv[2])
g1, g2 = cv2.cvtColor(sim, cv2.COLOR_BGR2GRAY), cv2.cvtColor(dig, cv2.COLOR_BGR2GRAY)
t = 0.85 * np.median(g2)
a, b = g1 < t, g2 < t
iou = (a & b).sum() / (a | b).sum()
def label(img, text):
    out = cv2.copyMakeBorder(img, 40, 0, 0, 0, cv2.BORDER_CONSTANT, value=(255, 255, 255))
    cv2.putText(out, text, (10, 28), cv2.FONT_HERSHEY_SIMPLEX, 0.8, (0, 0, 0), 2, cv2.LINE_AA)
    return out
gap = np.full((sim.shape[0] + 40, 16, 3), 255, np.uint8)
both = np.hstack([label(sim, "dobot-sim's paper"), gap, label(dig, "digital preview, same sheet")])
cv2.imwrite(sys.argv[3], both)
print(f"ink IoU {iou:.3f} ({a.sum()} / {b.sum()} ink pixels) -> {sys.argv[3]}")
PY
