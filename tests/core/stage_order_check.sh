#!/usr/bin/env bash
# ctest stage_order: core's stages are libraries in pipeline order (core/CMakeLists.txt), each
# compiled against an include folder that holds only its own and the earlier stages' headers.
# This proves the folders do their job, with the compiler itself:
#   - every header of a stage compiles from that stage's folder (it includes nothing later);
#   - a header of a stage does not compile from the stage before it (the later stage is not
#     there), so an upward include fails to build.
# Usage: stage_order_check.sh CXX STAGES_DIR "STAGE ..." -I... (the system include flags)
set -euo pipefail
cxx=$1
stages_dir=$2
read -r -a stages <<<"$3"
shift 3
flags=(-std=c++20 -fsyntax-only "$@")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "stage_order_check: $*" >&2; exit 1; }

previous=
for stage in "${stages[@]}"; do
  root=$stages_dir/$stage
  [[ -d $root/core/$stage ]] || fail "no include folder for $stage at $root"
  tu=$tmp/$stage.cpp
  : >"$tu"
  for h in "$root/core/$stage"/*.hpp; do echo "#include \"core/$stage/$(basename "$h")\"" >>"$tu"; done
  "$cxx" "${flags[@]}" -I "$root" "$tu" 2>"$tmp/err" ||
    fail "a header of $stage does not compile from its own stage's folder: $(head -c 2000 "$tmp/err")"
  if [[ -n $previous ]]; then
    first=$(head -n 1 "$tu")
    echo "$first" >"$tmp/upward.cpp"
    if "$cxx" "${flags[@]}" -I "$stages_dir/$previous" "$tmp/upward.cpp" 2>"$tmp/err"; then
      fail "$previous can include $stage's $first: the stage folders do not keep the order"
    fi
    grep -q "No such file or directory" "$tmp/err" || fail "unexpected error: $(head -c 2000 "$tmp/err")"
  fi
  echo "stage_order_check: $stage: $(wc -l <"$tu") headers compile from core_stages/$stage;" \
    "${previous:+not from $previous}"
  previous=$stage
done
echo "stage_order_check: ok"
