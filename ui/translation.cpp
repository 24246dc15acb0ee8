#include "ui/translation.hpp"

#include <QCoreApplication>
#include <QLibraryInfo>

namespace suiboku::ui {

Translation::Translation(const QLocale& locale) {
  auto ours = std::make_unique<QTranslator>();
  loaded_ = ours->load(locale, "suiboku", "_", ":/i18n");
  if (!loaded_) return;
  auto qt = std::make_unique<QTranslator>();
  if (qt->load(locale, "qtbase", "_", QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(qt.get());
    installed_.push_back(std::move(qt));
  }
  QCoreApplication::installTranslator(ours.get());
  installed_.push_back(std::move(ours));
}

Translation::~Translation() {
  for (const auto& t : installed_) QCoreApplication::removeTranslator(t.get());
}

}  // namespace suiboku::ui
