# The start every make_*_figures.sh that drives suiboku-cli shares; sourced, never run:
#
#   source "$(dirname "${BASH_SOURCE[0]}")/figures_setup.sh" "$@"
#
# Sets root (the repository), cli (the script's first argument, else build/app/suiboku-cli; the
# script stops when it is not executable: these scripts never build), images (docs/images, made)
# and tmp (a scratch folder, removed when the script exits); needs_dobot_sim adds the simulator.
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cli=${1:-$root/build/app/suiboku-cli}
figures_script=$(basename "$0")
[[ -f $cli && -x $cli ]] || {
  echo "$figures_script: no suiboku-cli at '$cli': build it (scripts/build.sh) or pass its path" >&2
  exit 1
}
images=$root/docs/images
mkdir -p "$images"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/suiboku-${figures_script%.sh}.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# For a script that paints on the simulated arm: sim (dobot-sim beside the CLI) and sim_pid (the
# one the script starts, killed with the scratch folder when it exits).
needs_dobot_sim() {
  sim=$(dirname "$cli")/dobot-sim
  [[ -x $sim ]] || { echo "$figures_script: no dobot-sim beside $cli" >&2; exit 1; }
  sim_pid=
  trap '[[ -n $sim_pid ]] && kill $sim_pid 2>/dev/null; rm -rf "$tmp"' EXIT
}
