#!/usr/bin/env bash
# Refreshes translations/suiboku_*.ts from the sources of the desktop application (ui/ and
# app/suiboku/) with Qt's lupdate (Debian: qt6-l10n-tools), parsing them with clang through the
# build's compilation database so that each message has the context tr() looks it up in (the
# class's full name, suiboku::ui::MainWindow). Run scripts/build.sh first. The build compiles
# the .ts files with lrelease into the application (ui/CMakeLists.txt).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lupdate=/usr/lib/qt6/bin/lupdate
[[ -x $lupdate ]] || lupdate=$(command -v lupdate)
[[ -f $root/build/compile_commands.json ]] || { echo "update_translations: build first" >&2; exit 1; }
cd "$root"
for ts in translations/suiboku_*.ts; do
  lang=${ts#translations/suiboku_}
  lang=${lang%.ts}
  # Core's option labels (core/base/option_spec.hpp) are marked with SUIBOKU_TRANSLATE_NOOP,
  # which lupdate reads as QT_TRANSLATE_NOOP; core is a project root so that they are kept.
  "$lupdate" -clang-parser build -project-roots "$root/ui" "$root/app/suiboku" "$root/core" \
    -tr-function-alias QT_TRANSLATE_NOOP+=SUIBOKU_TRANSLATE_NOOP \
    -locations none -no-obsolete -target-language "$lang" \
    ui/*.cpp ui/*.hpp app/suiboku/main.cpp -ts "$ts"
done
