#!/usr/bin/env bash
# Regenerates the figures of docs/ink-painting.md: the style swatches and λ × T_dip grids
# (`suiboku-cli style-sheet`) and the bunny's painting (paint → preview, front view: azimuth 0°,
# elevation 0°; the default pick). Never builds: run scripts/build.sh first.
#
#   scripts/make_ink_figures.sh [PATH/TO/suiboku-cli]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/figures_setup.sh" "$@"
"$cli" style-sheet -o "$images" --dpi 100
"$cli" paint "$root/models/bunny.ply" --azimuth 0 --elevation 0 -o "$tmp/bunny.suiboku"
"$cli" preview "$tmp/bunny.suiboku" -o "$images/bunny_painting.png" --dpi 100
echo "figures in $images"
