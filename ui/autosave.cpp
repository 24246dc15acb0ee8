#include "ui/autosave.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>

#include "ui/failure_report.hpp"

namespace suiboku::ui {
namespace {

constexpr int kIntervalMs = 30000;
const char* const kPendingKey = "autosave/pending";

}  // namespace

Autosave::Autosave(Document& doc, QWidget* window) : doc_(doc), window_(window) {
  timer_.setInterval(kIntervalMs);
  connect(&timer_, &QTimer::timeout, this, &Autosave::write_now);
  timer_.start();
}

QString Autosave::untitled_path() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return dir + "/untitled.suiboku.autosave";
}

QString Autosave::path() const {
  return doc_.file().empty() ? untitled_path()
                             : QString::fromStdString(doc_.file().string()) + ".autosave";
}

void Autosave::write_now() {
  if (!doc_.modified() || doc_.strokes().strokes.empty()) return;
  const QString p = path();
  QDir().mkpath(QFileInfo(p).absolutePath());
  guarded(
      window_, tr("Autosave"),
      [&] {
        doc_.save(p.toStdString(), true);
        QSettings().setValue(kPendingKey, p);
      },
      Report::StatusBar);
}

void Autosave::discard() const {
  QFile::remove(path());
}

void Autosave::end_session() const {
  QSettings().remove(kPendingKey);
  discard();
}

QString Autosave::pending() {
  const QString p = QSettings().value(kPendingKey).toString();
  return !p.isEmpty() && QFileInfo::exists(p) ? p : QString();
}

void Autosave::recovered() {
  QSettings().remove(kPendingKey);
}

}  // namespace suiboku::ui
