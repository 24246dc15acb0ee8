#!/usr/bin/env bash
# The scaling table and plot (docs/benchmarks.md, "Scaling to 2×10⁶ faces"): meshes from
# 10⁴ to 2×10⁶ faces made from the shipped bunny (tests/bench/scaling_meshes.hpp: CGAL edge
# collapse to a base size, then Loop subdivision), then
#   1. suiboku_scaling_tool make: each size written as binary PLY
#   2. suiboku_scaling_tool measure, one process per size under /usr/bin/time: a cold first view
#      (load, curvature, OC+SC+AR, depth buffer, hidden lines, raster at 1024²) → peak RSS
#   3. suiboku_scaling_bench: load, curvature, extraction per view (warm workspace), visibility +
#      raster at 1024², medians of REPS repetitions
# and prints the markdown table, writing docs/images/scaling.png (python3-matplotlib).
# Never builds: build the two targets first,
#   cmake --build build --target suiboku_scaling_tool suiboku_scaling_bench
#   scripts/make_scaling_figures.sh [BUILD_DIR]      (REPS=3 SIZES="10k ... 2M" by default)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
tool=$build/tests/bench/suiboku_scaling_tool
bench=$build/tests/bench/suiboku_scaling_bench
for exe in "$tool" "$bench"; do
  [[ -x $exe ]] || { echo "make_scaling_figures.sh: no $exe: build it first" >&2; exit 1; }
done
reps=${REPS:-3}
sizes=${SIZES:-10k 30k bunny 100k 300k 1M 2M}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/suiboku-scaling.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$root/docs/images"

: >"$tmp/memory.txt"
for s in $sizes; do
  "$tool" make "$s" "$tmp/$s.ply" >/dev/null
  /usr/bin/time -f "max_rss_kib=%M" -o "$tmp/time.txt" "$tool" measure "$tmp/$s.ply" >"$tmp/m.txt"
  echo "$s $(cat "$tmp/m.txt") $(cat "$tmp/time.txt")" | tee -a "$tmp/memory.txt"
  rm -f "$tmp/$s.ply"
done

SUIBOKU_SCALING_SIZES="$sizes" "$bench" --benchmark_repetitions="$reps" \
  --benchmark_report_aggregates_only=true --benchmark_format=json \
  --benchmark_out="$tmp/bench.json" --benchmark_out_format=json >/dev/null

# Debian's python3 (bootstrap.sh installs python3-matplotlib there), not a pyenv one on PATH.
/usr/bin/python3 - "$tmp/bench.json" "$tmp/memory.txt" "$root/docs/images/scaling.png" <<'PY'
import json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

bench = json.load(open(sys.argv[1]))
median, cpu, faces = {}, {}, {}
for b in bench["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    stage, size = b["run_name"].split("/")[:2]
    median[(stage, size)] = b["real_time"]  # ms, wall
    cpu[(stage, size)] = b["cpu_time"]  # ms, all threads of the process
    faces[size] = int(b["faces"])
memory = {}
for line in open(sys.argv[2]):
    parts = line.split()
    kv = dict(p.split("=") for p in parts[1:])
    memory[parts[0]] = max(int(kv["max_rss_kib"]), int(kv["peak_child_kib"])) / 1024.0
sizes = sorted(faces, key=faces.get)
stages = [("BM_Load", "load (PLY, real loader)"), ("BM_Curvature", "curvature"),
          ("BM_Extract", "extraction / view"), ("BM_Visibility", "visibility + raster 1024²")]
print(f"load average {bench['context'].get('load_avg')}; wall median (process CPU, all threads)")
print("| mesh | faces | load | curvature | extraction / view | visibility 1024² "
      "| extraction + visibility | peak RSS |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
for s in sizes:
    t = [median[(st, s)] for st, _ in stages]
    c = [cpu[(st, s)] for st, _ in stages]
    print(f"| {s} | {faces[s]:,} | {t[0]:.0f} ({c[0]:.0f}) ms | {t[1]:.0f} ({c[1]:.0f}) ms "
          f"| {t[2]:.1f} ({c[2]:.1f}) ms | {t[3]:.1f} ({c[3]:.1f}) ms "
          f"| {t[2] + t[3]:.1f} ({c[2] + c[3]:.1f}) ms | {memory.get(s, float('nan')):.0f} MiB |")

fig, (ax, am) = plt.subplots(1, 2, figsize=(11, 4.2))
x = [faces[s] for s in sizes]
for st, label in stages:
    ax.loglog(x, [median[(st, s)] for s in sizes], "o-", label=label)
ax.loglog(x, [median[("BM_Extract", s)] + median[("BM_Visibility", s)] for s in sizes], "k--",
          label="extraction + visibility")
ax.axhline(120, color="grey", lw=0.8, ls=":")
ax.axhline(2500, color="grey", lw=0.8, ls=":")
ax.set_xlabel("faces")
ax.set_ylabel("median wall time (ms); dotted: 120 ms, 2.5 s")
ax.set_title("time per stage (2 cores)")
ax.legend(fontsize=8)
ax.grid(True, which="both", alpha=0.3)
am.loglog(x, [memory.get(s, float("nan")) for s in sizes], "o-", color="tab:red")
am.axhline(2048, color="grey", lw=0.8, ls=":")
am.set_xlabel("faces")
am.set_ylabel("peak RSS (MiB)")
am.set_title("peak memory, first view (one process per size)")
am.grid(True, which="both", alpha=0.3)
fig.tight_layout()
fig.savefig(sys.argv[3], dpi=110)
PY
