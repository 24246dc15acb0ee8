#!/usr/bin/env bash
# Builds the headless programs without Qt (SUIBOKU_BUILD_GUI=OFF, and CMake told that Qt 6 is not
# there, so that any use of it fails to configure) into build-headless/, then paints, plans and
# checks that neither program loads a Qt library.
#   scripts/headless_build_check.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-headless
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSUIBOKU_BUILD_GUI=OFF \
  -DSUIBOKU_BUILD_TESTS=OFF -DSUIBOKU_BUILD_BENCHMARKS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_Qt6=ON \
  "${launcher[@]}" >/dev/null
cmake --build "$build" --parallel "$(nproc)" --target suiboku-cli dobot-sim
for p in suiboku-cli dobot-sim; do
  if ldd "$build/app/$p" | grep -q libQt6; then
    echo "headless_build_check: $p links Qt" >&2
    exit 1
  fi
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/app/suiboku-cli" paint "$root/models/bunny.ply" -o "$tmp/bunny.suiboku"
"$build/app/suiboku-cli" plan "$tmp/bunny.suiboku" -o "$tmp/program.json"
"$build/app/dobot-sim" --help >/dev/null
echo "headless_build_check: suiboku-cli and dobot-sim built without Qt; paint and plan ran"
