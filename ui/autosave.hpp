// Autosave and recovery: every 30 s a modified painting is written, atomically, beside its
// project as PROJECT.suiboku.autosave (an untitled one in the application's data folder), and
// QSettings' "autosave/pending" names it until the session ends cleanly; a session that did not
// finds it there (pending) and offers to recover it. Writing never interrupts the user: a failed
// autosave is a status-bar note.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <QWidget>

#include "ui/document.hpp"

namespace suiboku::ui {

class Autosave : public QObject {
  Q_OBJECT

 public:
  // `window` gets the notes; it owns the autosave as a member, after `doc`.
  Autosave(Document& doc, QWidget* window);
  // Where the document autosaves.
  QString path() const;
  // An untitled painting's autosave.
  static QString untitled_path();
  // Writes the document now when it is modified and has strokes.
  void write_now();
  // The autosave gives way: the painting was saved, closed or discarded.
  void discard() const;
  // A clean exit: nothing is left to recover.
  void end_session() const;
  // A leftover autosave from a session that did not end cleanly, if any.
  static QString pending();
  // The autosave was recovered: no longer pending.
  static void recovered();

 private:
  Document& doc_;
  QWidget* window_;
  QTimer timer_;
};

}  // namespace suiboku::ui
