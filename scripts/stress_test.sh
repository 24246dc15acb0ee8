#!/usr/bin/env bash
# Runs the whole suite (scripts/test.sh: installs, builds, runs every test) with every core
# busy: one busy loop per core (or --busy N loops), as on a CI machine shared with other work.
# It must pass: no test may depend on wall-clock speed. The loops end with the script, however
# it ends. Prints the load average before and after and the suite's wall time.
#   scripts/stress_test.sh [--busy N]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
busy=$(nproc)
while (($#)); do
  case $1 in
    --busy)
      [[ ${2:-} =~ ^[0-9]+$ ]] || { echo "stress_test: --busy needs a count" >&2; exit 2; }
      busy=$2
      shift 2
      ;;
    *) echo "usage: scripts/stress_test.sh [--busy N]" >&2; exit 2 ;;
  esac
done

loops=()
stop_loops() {
  ((${#loops[@]})) && kill "${loops[@]}" 2>/dev/null || true
  ((${#loops[@]})) && wait "${loops[@]}" 2>/dev/null || true
}
trap stop_loops EXIT
trap 'exit 130' INT TERM
for ((i = 0; i < busy; ++i)); do
  (while :; do :; done) &
  loops+=($!)
done

echo "stress_test: $busy busy loops on $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
start=$(date +%s)
status=0
"$root/scripts/test.sh" || status=$?
echo "stress_test: scripts/test.sh exited $status after $(($(date +%s) - start)) s;" \
  "load $(cut -d' ' -f1-3 /proc/loadavg)"
exit "$status"
