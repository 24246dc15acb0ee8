#!/usr/bin/env bash
# ctest debian_package: `cpack -G DEB` builds the package, `dpkg -I` reads it, its dependencies
# are the runtime libraries (dpkg-shlibdeps: Qt 6 widgets, OpenCV, assimp, …) and `dpkg -c` lists
# the installed programs, data and desktop integration under /usr.
# Usage: deb_test.sh BUILD_DIR
set -euo pipefail
build=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "deb_test: $*" >&2; exit 1; }

(cd "$tmp" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/out" >/dev/null)
deb=$(find "$tmp/out" -maxdepth 1 -name 'suiboku_*.deb' | head -n 1)
[[ -n $deb ]] || fail "cpack made no .deb"
info=$(dpkg -I "$deb")
echo "$info"
depends=$(dpkg -f "$deb" Depends)
for lib in libqt6widgets6 libqt6gui6 libqt6core6 libopencv-dnn libassimp libnlopt libserialport \
  libssl3 libstdc++6 libpng16-16 libturbojpeg0; do
  [[ $depends == *"$lib"* ]] || fail "Depends lacks $lib: $depends"
done
# Only the OpenCV modules the product loads (core/CMakeLists.txt): not imgcodecs, not contrib.
for lib in libopencv-imgcodecs libopencv-ximgproc; do
  [[ $depends != *"$lib"* ]] || fail "Depends has $lib: $depends"
done
[[ $(dpkg -f "$deb" Package) == suiboku ]] || fail "package name"
contents=$(dpkg -c "$deb")
for f in ./usr/bin/suiboku ./usr/bin/suiboku-cli ./usr/bin/dobot-sim \
  ./usr/share/suiboku/models/simplifier.onnx ./usr/share/applications/suiboku.desktop \
  ./usr/share/mime/packages/suiboku.xml ./usr/share/icons/hicolor/scalable/apps/suiboku.svg; do
  grep -q " $f\$" <<<"$contents" || fail "package lacks $f"
done
# Debian's policy checker: no error and no warning (information tags are allowed).
command -v lintian >/dev/null || fail "lintian is not installed (scripts/bootstrap.sh installs it)"
status=0
tags=$(lintian --tag-display-limit 0 "$deb" 2>"$tmp/lintian.err") || status=$?
echo "$tags"
# 0: no error tag, 1: error tags; anything else is lintian itself failing.
((status <= 1)) || fail "lintian failed ($status): $(cat "$tmp/lintian.err")"
grep -qE '^[EW]: ' <<<"$tags" && fail "lintian reports errors or warnings"
echo "deb_test: ok"
