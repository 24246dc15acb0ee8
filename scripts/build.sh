#!/usr/bin/env bash
# Configures and builds Suiboku (Release, all cores) into build/. Used by demo.sh and test.sh.
# Compiles through ccache when it is installed (bootstrap.sh installs it), so a rebuild of
# unchanged sources, or of another checkout of the same tree, costs seconds.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" >/dev/null
cmake --build "$root/build" --parallel "$(nproc)"
