// The calibration wizard's jog pad (ui/calibration_wizard.hpp): fixed steps of 10, 1 or 0.1 mm
// (r: degrees) along the arm's axes, by its buttons or by the keys — ↑ ↓ x (away from / towards
// the base), ← → y (left / right), Page Up / Page Down z — with where the tip is now.
#pragma once

#include <QButtonGroup>
#include <QLabel>
#include <QWidget>

namespace suiboku::ui {

class CalibrationWizard;

class JogPad : public QWidget {
  Q_OBJECT

 public:
  explicit JogPad(CalibrationWizard& wizard, QWidget* parent = nullptr);
  double step() const;  // the chosen step, mm
  // One step along axis 0 x, 1 y, 2 z, 3 r, in the direction of `sign`.
  void jog(int axis, int sign);
  void show_position();  // reads the pose
  QLabel* status() { return status_; }

 signals:
  void moved();

 protected:
  void keyPressEvent(QKeyEvent* e) override;

 private:
  CalibrationWizard& wizard_;
  QButtonGroup* steps_;
  QLabel *position_, *status_;
};

}  // namespace suiboku::ui
