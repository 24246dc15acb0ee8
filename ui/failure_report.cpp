#include "ui/failure_report.hpp"

#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>

namespace suiboku::ui {
namespace {

QStatusBar* status_bar_of(QWidget* from) {
  auto* window = from ? qobject_cast<QMainWindow*>(from->window()) : nullptr;
  return window ? window->statusBar() : nullptr;
}

// A window-modal box, opened (never exec()ed), deleted when closed.
void open_box(QWidget* from, const QString& title, const QString& message, const char* name) {
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok,
                              from ? from->window() : nullptr);
  box->setObjectName(name);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(from ? Qt::WindowModal : Qt::ApplicationModal);
  box->open();
}

}  // namespace

void report_failure(QWidget* from, const QString& action, const QString& message) {
  if (QStatusBar* bar = status_bar_of(from)) bar->showMessage(action + " failed: " + message);
  open_box(from, action + " failed", message, "failure_dialog");
}

void report_warning(QWidget* from, const QString& title, const QString& message) {
  if (QStatusBar* bar = status_bar_of(from)) bar->showMessage(title + ": " + message);
  open_box(from, title, message, "warning_dialog");
}

void report_note(QWidget* from, const QString& note, int timeout_ms) {
  if (QStatusBar* bar = status_bar_of(from))
    bar->showMessage(note, timeout_ms);
  else
    qInfo("%s", qPrintable(note));  // a widget outside a window: the log is its status bar
}

}  // namespace suiboku::ui
