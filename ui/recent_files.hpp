// The recent files (File → Open recent): the files that opened, newest first, at most 8, kept
// with QSettings ("files/recent") and stored absolute, so an entry opens whatever folder the
// next session starts in. An autosave is never one (recovering opens those).
#pragma once

#include <QMenu>
#include <QString>
#include <QStringList>
#include <functional>

namespace suiboku::ui {

class RecentFiles {
 public:
  // `menu` lists them; choosing one calls `open`, and a file that no longer opens (open false)
  // leaves the list.
  RecentFiles(QMenu* menu, std::function<bool(const QString&)> open);
  void add(const QString& path);
  void remove(const QString& path);  // as typed or absolute
  static QStringList list();

 private:
  void rebuild_menu();
  QMenu* menu_;
  std::function<bool(const QString&)> open_;
};

}  // namespace suiboku::ui
