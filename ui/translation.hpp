// The application's translations (translations/suiboku_LANG.ts, compiled by lrelease at build time
// into the :/i18n/ resources): install_translation() loads the one for a locale — the user's
// QLocale by default — with Qt's own (its dialogs' buttons) where the system has them, and
// installs them on the application. Widgets built afterwards speak that language.
#pragma once

#include <QLocale>
#include <QTranslator>
#include <memory>
#include <vector>

namespace suiboku::ui {

class Translation {
 public:
  // Loads and installs the translations for `locale`; loaded() is false when Suiboku has none
  // for it (the English source text stays).
  explicit Translation(const QLocale& locale = QLocale());
  ~Translation();  // uninstalls them
  Translation(const Translation&) = delete;
  Translation& operator=(const Translation&) = delete;
  bool loaded() const { return loaded_; }

 private:
  std::vector<std::unique_ptr<QTranslator>> installed_;
  bool loaded_ = false;
};

}  // namespace suiboku::ui
