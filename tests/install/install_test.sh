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
# The validators are installed by scripts/bootstrap.sh: a missing one fails, never skips.
out=$(desktop-file-validate "$p/share/applications/suiboku.desktop" 2>&1) ||
  fail "desktop-file-validate: $out"
[[ -z $out ]] || fail "desktop-file-validate is not clean: $out"
xmllint --noout "$p/share/icons/hicolor/scalable/apps/suiboku.svg" \
  "$p/share/mime/packages/suiboku.xml"

# Every MIME type the desktop file claims is defined: by the system's database or by ours.
mime=$tmp/mime-home
mkdir -p "$mime/mime/packages"
cp "$p/share/mime/packages/suiboku.xml" "$mime/mime/packages/"
update-mime-database "$mime/mime" >/dev/null 2>&1
claimed=$(sed -n 's/^MimeType=//p' "$p/share/applications/suiboku.desktop" | tr ';' ' ')
for type in $claimed; do
  grep -qx "$type" "$mime/mime/types" /usr/share/mime/types ||
    fail "the desktop file claims $type, which no MIME database defines"
done
# A file manager opens a .ply in Suiboku: its type is the one the desktop file claims.
cp "$p/share/suiboku/models/bunny.ply" "$tmp/bunny.ply"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$tmp/triangle.off"
type=$(XDG_DATA_HOME=$mime XDG_CURRENT_DESKTOP='' xdg-mime query filetype "$tmp/bunny.ply")
[[ $type == model/x-ply ]] || fail "xdg-mime query filetype bunny.ply: '$type'"
type=$(XDG_DATA_HOME=$mime XDG_CURRENT_DESKTOP='' xdg-mime query filetype "$tmp/triangle.off")
[[ $type == model/x-off ]] || fail "xdg-mime query filetype triangle.off: '$type'"

# The man pages (help2man, from --help) and the Debian copyright and changelog.
for program in suiboku suiboku-cli dobot-sim; do
  page=$p/share/man/man1/$program.1.gz
  [[ -s $page ]] || fail "missing man page $page"
  zcat "$page" | grep -q '^\.TH "\?'"${program^^}" || fail "$page is not a man page of $program"
done
zcat "$p/share/man/man1/dobot-sim.1.gz" | grep -q -- 'time\\-scale' ||
  fail "dobot-sim's man page lacks its usage"
grep -q '^License: MIT' "$p/share/doc/suiboku/copyright" || fail "copyright file"
zcat "$p/share/doc/suiboku/changelog.gz" | head -n 1 | grep -q "^suiboku ($version)" ||
  fail "changelog.gz does not start with this version"
# The installed docs read whole: every relative link lands on an installed file.
/usr/bin/python3 "$(dirname "$0")/check_doc_links.py" "$p/share/doc/suiboku"
echo "install_test: ok"
