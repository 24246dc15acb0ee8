#!/usr/bin/env bash
# Regenerates the figures of docs/planning.md (fit iterations, calibration fit, velocity profile)
# with build/app/suiboku-figures. Never builds: run scripts/build.sh first.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${1:-$root/build/app/suiboku-figures}
[[ -x $bin ]] || { echo "make_planning_figures.sh: no suiboku-figures at '$bin' (run scripts/build.sh)" >&2; exit 1; }
"$bin" "$root/docs/images"
