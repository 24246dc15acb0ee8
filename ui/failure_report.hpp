// Where the GUI tells the user what went wrong, in one place for every widget:
//   report_failure  an action the user started failed (open, save, export, extract, an edit, a
//                   plan): a window-modal message box naming the action and core's Error message
//                   (opened, not exec()ed: no nested event loop, so a worker's signals and a test
//                   go on), and the same line in the window's status bar;
//   report_warning  something the user should know that stops nothing (a reopened project's mesh
//                   changed since it was saved): the same non-blocking box, titled `title`,
//                   named "warning_dialog";
//   report_note     a passing note (a cancelled extract, a hint): the window's status bar only.
// failure_of() is the one try/catch: it runs an action and returns the message of what it threw
// (core's Error, or any std::exception). guarded() reports that message as the action's failure;
// workers, which cannot report themselves, hand it to the UI thread, and the calibration pages
// show it in their own status line. Nothing is swallowed.
#pragma once

#include <QString>
#include <QWidget>
#include <exception>
#include <utility>

namespace suiboku::ui {

void report_failure(QWidget* from, const QString& action, const QString& message);
void report_warning(QWidget* from, const QString& title, const QString& message);
void report_note(QWidget* from, const QString& note, int timeout_ms = 5000);

// How a failure is told: a dialog (the user started the action) or the status bar (the user
// did not: an autosave, a port scan; or asked for no dialog).
enum class Report { Dialog, StatusBar };

// Runs `action`; empty when it returned, else the message of what it threw (never empty).
template <class Action>
QString failure_of(Action&& action) {
  try {
    action();
    return {};
  } catch (const std::exception& e) {
    const QString message = QString::fromUtf8(e.what());
    return message.isEmpty() ? QStringLiteral("failed") : message;
  }
}

// Runs `action`; true when it returned, false (reported) when it threw.
template <class Action>
bool guarded(QWidget* from, const QString& what, Action&& action, Report how = Report::Dialog) {
  const QString message = failure_of(std::forward<Action>(action));
  if (message.isEmpty()) return true;
  if (how == Report::Dialog)
    report_failure(from, what, message);
  else
    report_note(from, what + " failed: " + message, 0);
  return false;
}

}  // namespace suiboku::ui
