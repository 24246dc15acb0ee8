#!/usr/bin/env bash
# The Dobot link under an independent man-in-the-middle (tests/support/dobot_mitm.cpp): for each
# seed, dobot-sim behind dobot-mitm dropping 1 % of the bytes and flipping one or two adjacent bits
# in 1 % in each direction, and holding back 30 % of the replies 0–50 ms; `suiboku-cli draw` with
# --resume after every failure. Prints a Markdown table: per seed the resumes, the link's counts,
# the time, and whether the executed CP targets equal the fault-free run's (docs/benchmarks.md).
#
#   scripts/link_faults.sh [SEEDS (20)] [STROKES (12)] [BUILD_DIR (build)]
# STROKES: the first strokes of the 256² bunny's program (fewer, faster).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seeds=${1:-20}
strokes=${2:-12}
build=${3:-$root/build}
cli=$build/app/suiboku-cli sim=$build/app/dobot-sim mitm=$build/tests/dobot-mitm
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

"$cli" paint "$root/models/bunny.ply" --size 256 --simplifier none -o "$work/b.suiboku" >/dev/null
"$cli" plan "$work/b.suiboku" -o "$work/full.json" >/dev/null
# The program's first STROKES strokes (every motion up to the last one of stroke STROKES).
/usr/bin/python3 - "$work/full.json" "$work/p.json" "$strokes" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
seen, end = [], 0
for k, m in enumerate(doc["motions"]):
    s = m.get("stroke", 0)
    if s and s not in seen:
        seen.append(s)
    if s and len(seen) <= int(sys.argv[3]):
        end = k
doc["motions"] = doc["motions"][: end + 1]
json.dump(doc, open(sys.argv[2], "w"))
PY

# Starts a process that prints its port on its first line; sets $port and appends to pids.
start() {
  local out=$1
  shift
  rm -f "$out"
  "$@" >"$out" 2>>"$work/stderr" &
  pids+=($!)
  until [ -s "$out" ]; do sleep 0.05; done
  port=$(head -1 "$out")
}
# The CP targets a trace executed, one per line.
cp_targets() {
  /usr/bin/python3 -c "
import json, sys
for c in json.load(open(sys.argv[1]))['commands']:
    if c['id'] == 91 and c['moved']: print(c['to'])" "$1"
}
stop_all() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; wait "$p" 2>/dev/null || true; done
  pids=()
}

start "$work/clean.port" "$sim" --time-scale 50 --trace "$work/clean.json"
"$cli" draw "$work/p.json" --port "$port" --journal "$work/clean.journal" >/dev/null 2>&1
stop_all
cp_targets "$work/clean.json" >"$work/clean.txt"
echo "program: the first $strokes strokes of the 256² bunny, $(wc -l <"$work/clean.txt") CP moves"
echo
echo "| seed | resumes | timeouts | lost acks | resent | implausible | read-backs | recoveries | s | CP targets |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
for seed in $(seq 1 "$seeds"); do
  rm -f "$work/j"
  start "$work/sim.port" "$sim" --time-scale 50 --trace "$work/t.json"
  start "$work/mitm.port" "$mitm" --device "$port" --drop-rate 0.01 --flip-rate 0.01 --seed "$seed"
  t0=$(date +%s.%N)
  resumes=0
  totals=(0 0 0 0 0 0 0)
  while true; do
    # As the errors say: --resume once the journal exists (a failure before the drawing started
    # leaves none, and the same command runs again).
    flag=""
    [ -e "$work/j" ] && flag=--resume
    if "$cli" draw "$work/p.json" --port "$port" --journal "$work/j" --reply-timeout-ms 80 \
      $flag >"$work/out" 2>&1; then
      break
    fi
    resumes=$((resumes + 1))
    [ "$resumes" -gt 12 ] && break
  done
  t1=$(date +%s.%N)
  stop_all
  line=$(grep -a "^drew" "$work/out" || true)
  counts=$(echo "$line" | grep -oE '[0-9]+ (timeouts|lost acks|commands resent|implausible|parameter sets|stuck-queue)' |
    awk '{printf "%s | ", $1}' || true)
  [ -n "$counts" ] || counts="(did not finish: $(tail -c 300 "$work/out" | tr '\n\r' '  ')) | | | | | | "
  cp_targets "$work/t.json" >"$work/t.txt"
  same=$(cmp -s "$work/clean.txt" "$work/t.txt" && echo "equal" || echo "DIFFER")
  printf "| %d | %d | %s%.0f | %s |\n" "$seed" "$resumes" "$counts" "$(echo "$t1 - $t0" | bc)" "$same"
done
