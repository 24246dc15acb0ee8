#include "ui/recent_files.hpp"

#include <QFileInfo>
#include <QSettings>

namespace suiboku::ui {
namespace {

constexpr int kMaxRecent = 8;
const char* const kKey = "files/recent";

}  // namespace

RecentFiles::RecentFiles(QMenu* menu, std::function<bool(const QString&)> open)
    : menu_(menu), open_(std::move(open)) {
  rebuild_menu();
}

void RecentFiles::add(const QString& typed) {
  if (typed.endsWith(".autosave", Qt::CaseInsensitive)) return;
  const QString path = QFileInfo(typed).absoluteFilePath();
  QSettings s;
  QStringList recent = s.value(kKey).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  s.setValue(kKey, recent);
  rebuild_menu();
}

void RecentFiles::remove(const QString& typed) {
  if (typed.isEmpty()) return;
  QSettings s;
  QStringList recent = s.value(kKey).toStringList();
  if (recent.removeAll(typed) + recent.removeAll(QFileInfo(typed).absoluteFilePath()) == 0) return;
  s.setValue(kKey, recent);
  rebuild_menu();
}

QStringList RecentFiles::list() {
  return QSettings().value(kKey).toStringList();
}

void RecentFiles::rebuild_menu() {
  menu_->clear();
  const QStringList recent = list();
  for (const QString& p : recent) {
    QAction* a = menu_->addAction(QFileInfo(p).fileName(), menu_, [this, p] {
      if (!open_(p)) remove(p);
    });
    a->setToolTip(p);
    a->setStatusTip(p);
  }
  menu_->setEnabled(!recent.isEmpty());
}

}  // namespace suiboku::ui
