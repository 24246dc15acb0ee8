#!/usr/bin/env bash
# Builds and runs the libFuzzer target for the Dobot frame parser with clang (ASan + UBSan).
#
#   scripts/fuzz.sh [RUNS]      (default 200000; CI runs a bounded run, docs report a long one)
#
# Exits non-zero on any crash, sanitizer report or failed round trip.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=${1:-200000}
out=${FUZZ_BUILD_DIR:-$root/build/fuzz}
mkdir -p "$out"
clang++ -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -I"$root" "$root/dobot/protocol.cpp" "$root/tests/dobot/fuzz_frame_parser.cpp" -o "$out/fuzz_frame_parser"
corpus=$(mktemp -d "${TMPDIR:-/tmp}/suiboku-fuzz.XXXXXX")
trap 'rm -rf "$corpus"' EXIT
# Seeds: the reference's worked examples.
printf '\xaa\xaa\x02\x0a\x00\xf6' >"$corpus/get_pose"
printf '\xaa\xaa\x0a\x54\x03\x05\x00\x00\x00\x00\x00\x00\x00\xa4' >"$corpus/queued_reply"
"$out/fuzz_frame_parser" -runs="$runs" -seed=1 -max_len=512 "$corpus" 2>&1 | tail -n 5
