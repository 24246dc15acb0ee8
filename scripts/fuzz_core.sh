#!/usr/bin/env bash
# Builds and runs the libFuzzer targets for core's file readers with clang (ASan + UBSan): the
# mesh loader (PLY, OFF, OBJ, STL), the project, calibration and program parsers, the image
# readers (libpng, TurboJPEG) and the ONNX model loading path. Core's stage libraries are built
# once with the sanitizers into $FUZZ_BUILD_DIR/core.
#
#   scripts/fuzz_core.sh [RUNS] [TARGET...]   (default 20000 runs each, every target;
#                                              CI runs a bounded run, docs report long ones;
#                                              FUZZ_MESH_LOADER_RUNS overrides RUNS for the
#                                              forked loader, the slow one)
#   targets: mesh_checks mesh_reader mesh_loader project calibration program image simplifier
#   (mesh_checks: the loader's in-process checks, fast; mesh_reader: assimp itself in-process, in
#   libFuzzer's fork mode past assimp's own crashes, each crashing input then replayed through the
#   real loader, which must answer an Error; mesh_loader: the whole load through the forked
#   reader, a few dozen runs a second)
#
# Exits non-zero on any crash, sanitizer report, unexpected exception or failed round trip.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=${1:-20000}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(mesh_checks mesh_reader mesh_loader project calibration program image simplifier)
out=${FUZZ_BUILD_DIR:-$root/build/fuzz}
flags="-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root" -B "$out/core" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags -fsanitize=fuzzer-no-link" -DSUIBOKU_BUILD_TESTS=OFF \
  -DSUIBOKU_BUILD_BENCHMARKS=OFF -DSUIBOKU_BUILD_GUI=OFF "${launcher[@]}" >/dev/null
# The last stage depends on every other (core/CMakeLists.txt); they link latest first.
cmake --build "$out/core" --target suiboku_core_pipeline >/dev/null
# The stages as the top CMakeLists.txt lists them (SUIBOKU_CORE_STAGES), linked in reverse.
read -r -a stages <<<"$(sed -n '/^set(SUIBOKU_CORE_STAGES/,/)/p' "$root/CMakeLists.txt" |
  tr -d '()\n' | sed 's/set//; s/SUIBOKU_CORE_STAGES//')"
[ ${#stages[@]} -gt 5 ] || { echo "fuzz_core.sh: cannot read SUIBOKU_CORE_STAGES" >&2; exit 1; }
libs=""
for ((i = ${#stages[@]} - 1; i >= 0; i--)); do
  libs+="$out/core/core/libsuiboku_core_${stages[i]}.a "
done
libs+="-lassimp -lnlopt -lcrypto $(pkg-config --libs opencv4 libpng libturbojpeg)"

declare -A source=(
  [mesh_checks]=tests/core/mesh/fuzz_mesh_file_checks.cpp
  [mesh_reader]=tests/core/mesh/fuzz_mesh_reader.cpp
  [mesh_loader]=tests/core/mesh/fuzz_mesh_loader.cpp [project]=tests/core/pipeline/fuzz_project.cpp
  [calibration]=tests/core/robot/fuzz_calibration.cpp [program]=tests/core/planning/fuzz_program.cpp
  [image]=tests/core/io/fuzz_image_io.cpp
  [simplifier]=tests/core/simplify/fuzz_simplifier.cpp)
cli=${SUIBOKU_CLI:-$root/build/app/suiboku-cli}
seeds=$(mktemp -d "${TMPDIR:-/tmp}/suiboku-fuzz-core.XXXXXX")
trap 'rm -rf "$seeds"' EXIT
/usr/bin/python3 "$root/tests/corpus/make_seeds.py" "$seeds" "$cli"
build_target() {
  # shellcheck disable=SC2086
  clang++ -std=c++20 $flags -fsanitize=fuzzer -I"$root" -isystem /usr/include/eigen3 \
    -isystem /usr/include/opencv4 "$root/${source[$1]}" $libs -o "$out/fuzz_$1"
}

# mesh_reader: assimp crashes in-process are expected (the product isolates them); each crashing,
# hanging or exhausting input must still come out of the real, forked loader as an Error.
replay_reader_findings() {
  local found=("$out"/fuzz_mesh_reader-*)
  [ -e "${found[0]}" ] || { echo "fuzz_mesh_reader: no input crashed assimp"; return 0; }
  echo "fuzz_mesh_reader: ${#found[@]} inputs crashed, hung or exhausted assimp in-process;" \
    "replaying them through the forked loader"
  build_target mesh_loader  # never a stale binary from an earlier run
  ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 "$out/fuzz_mesh_loader" \
    -timeout=20 "${found[@]}" >"$out/fuzz_mesh_reader.replay.log" 2>&1 ||
    { tail -n 40 "$out/fuzz_mesh_reader.replay.log" >&2; echo "fuzz_mesh_reader: replay FINDING" >&2; exit 1; }
  echo "fuzz_mesh_reader: the forked loader answered every one with an Error"
}

rm -f "$out"/fuzz_mesh_reader-*
for t in "${targets[@]}"; do
  build_target "$t"
  mkdir -p "$seeds/$t"
  case $t in mesh_checks | mesh_reader) cp "$seeds/mesh_loader/"* "$seeds/$t/" ;; esac
  if [ "$t" = image ]; then  # small PNGs (gray, BGR, BGRA, palette-free) and JPEGs to mutate
    /usr/bin/python3 -c "import cv2, numpy as np, sys
rng = np.random.default_rng(1)
for n, m in (('g', rng.integers(0, 256, (9, 7), np.uint8)), ('c', rng.integers(0, 256, (6, 8, 3), np.uint8)),
             ('a', rng.integers(0, 256, (5, 5, 4), np.uint8))):
    cv2.imwrite(sys.argv[1] + '/' + n + '.png', m)
    if m.ndim < 3 or m.shape[2] == 3: cv2.imwrite(sys.argv[1] + '/' + n + '.jpg', m)" "$seeds/$t"
  fi
  target_runs=$runs
  if [ "$t" = mesh_loader ]; then target_runs=${FUZZ_MESH_LOADER_RUNS:-$runs}; fi
  # The JSON parsers' cost grows with the input; short inputs (make_seeds.py writes short seeds
  # with every field) keep them at thousands of runs a second.
  case $t in project | calibration | program) max_len=8192 ;; *) max_len=65536 ;; esac
  mode=()
  if [ "$t" = mesh_reader ]; then
    mode=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
  fi
  echo "== fuzz_$t: $target_runs runs"
  # -rss_limit_mb: the forked mesh reader and OpenCV count; a leak still shows as a report.
  status=0
  ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 "$out/fuzz_$t" -runs="$target_runs" -seed=1 -max_len=$max_len -timeout=20 -artifact_prefix="$out/fuzz_$t-" \
    -rss_limit_mb=4096 "${mode[@]}" "$seeds/$t" >"$out/fuzz_$t.log" 2>&1 || status=$?
  grep -E "^(#[0-9]+ +DONE|Done [0-9]+ runs|==[0-9]+==ERROR|SUMMARY|INFO: fuzzed for|INFO: exiting)" "$out/fuzz_$t.log" || true
  [ "$status" -eq 0 ] || { tail -n 40 "$out/fuzz_$t.log" >&2; echo "fuzz_$t: FINDING" >&2; exit 1; }
  if [ "$t" = mesh_reader ]; then replay_reader_findings; fi
done
