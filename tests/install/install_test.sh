#!/usr/bin/env bash
# ctest install_tree: `cmake --install` into a temporary prefix, then the installed programs run
# from there: `suiboku --version` (no display) and `suiboku-cli paint` on the installed bunny with
# the installed simplifier (found relative to the executable, core/io/data_files.hpp), and the
# desktop file, icon and MIME type are where the desktop looks for them.
# Usage: install_test.sh BUILD_DIR VERSION
set -euo pipefail
build=$1
version=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
# The tree moves: the programs find their data relative to themselves, not to the prefix.
mv "$tmp/prefix" "$tmp/moved"
p=$tmp/moved
for f in bin/suiboku bin/suiboku-cli bin/dobot-sim share/suiboku/models/bunny.ply \
  share/suiboku/models/simplifier.onnx share/suiboku/resources/calibration.json share/suiboku/icons/merge.svg \
  share/applications/suiboku.desktop share/icons/hicolor/scalable/apps/suiboku.svg \
  share/mime/packages/suiboku.xml share/doc/suiboku/README.md share/doc/suiboku/docs/user-guide.md; do
  [[ -e $p/$f ]] || fail "missing $f"
done

out=$(env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$p/bin/suiboku" --version)
[[ $out == "suiboku $version" ]] || fail "suiboku --version printed '$out'"

out=$("$p/bin/suiboku-cli" paint "$p/share/suiboku/models/bunny.ply" -o "$tmp/bunny.suiboku")
echo "$out"
[[ $out == *"simplifier $p/share/suiboku/models/simplifier.onnx"* ]] ||
  fail "paint did not use the installed simplifier"
[[ -s $tmp/bunny.suiboku ]] || fail "paint wrote no project"
"$p/bin/suiboku-cli" plan "$tmp/bunny.suiboku" -o "$tmp/program.json" >/dev/null ||
  fail "plan with the installed calibration failed"

grep -qx 'Exec=suiboku %f' "$p/share/applications/suiboku.desktop" || fail "desktop Exec"
grep -q 'application/x-suiboku-project' "$p/share/applications/suiboku.desktop" ||
  fail "desktop file does not open projects"
grep -q '<glob pattern="\*.suiboku"/>' "$p/share/mime/packages/suiboku.xml" || fail "MIME glob"
if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$p/share/applications/suiboku.desktop"
fi
if command -v xmllint >/dev/null; then
  xmllint --noout "$p/share/icons/hicolor/scalable/apps/suiboku.svg" \
    "$p/share/mime/packages/suiboku.xml"
fi
echo "install_test: ok"
