// A line edit for a file path (the robot panel's calibration file): while it is not being edited
// it shows the path elided in the middle, so the start of the path and the file name both stay in
// view, and its tooltip always gives the whole path, however narrow the field.
// Focused, it is a plain QLineEdit; text() is always the whole path.
#pragma once

#include <QLineEdit>

namespace suiboku::ui {

class PathField : public QLineEdit {
  Q_OBJECT

 public:
  explicit PathField(const QString& path = {}, QWidget* parent = nullptr);
  // What the field shows while not focused: the path elided in the middle to its width.
  QString shown_text() const;

 protected:
  void paintEvent(QPaintEvent*) override;
};

}  // namespace suiboku::ui
