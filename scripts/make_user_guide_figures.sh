#!/usr/bin/env bash
# Regenerates docs/images/guide/*.png, the user guide's screenshots of the real application, under
# Xvfb (xvfb-run, installed by scripts/bootstrap.sh). Never builds: run scripts/build.sh first.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=$root/build/app/suiboku-screenshots
[[ -x $bin ]] || { echo "make_user_guide_figures.sh: no $bin (run scripts/build.sh)" >&2; exit 1; }
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
chmod 700 "$XDG_RUNTIME_DIR"
QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 2600x1500x24" "$bin" "$root/docs/images/guide"
