#!/usr/bin/env bash
# Checks that every tracked C++ source is formatted as .clang-format says (no file is changed).
# Run by ctest as format_check; fix a failure with `clang-format -i FILE`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if [ "${#files[@]}" -eq 0 ]; then
  echo "check_format.sh: no tracked sources found under $root" >&2
  exit 1
fi
clang-format --dry-run -Werror "${files[@]}"
echo "check_format.sh: ${#files[@]} files formatted"
