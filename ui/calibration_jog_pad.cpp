#include "ui/calibration_jog_pad.hpp"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

#include "ui/calibration_wizard.hpp"

namespace suiboku::ui {

JogPad::JogPad(CalibrationWizard& wizard, QWidget* parent)
    : QWidget(parent), wizard_(wizard), steps_(new QButtonGroup(this)) {
  setObjectName("jog_pad");
  setFocusPolicy(Qt::StrongFocus);
  auto* grid = new QGridLayout;
  const auto button = [&](const QString& text, const char* name, int axis, int sign, int row,
                          int col) {
    auto* b = new QPushButton(text);
    b->setObjectName(name);
    b->setFocusPolicy(Qt::NoFocus);  // the keys stay with the pad
    connect(b, &QPushButton::clicked, this, [this, axis, sign] { jog(axis, sign); });
    grid->addWidget(b, row, col);
  };
  button(tr("x+ (↑)"), "x_plus", 0, +1, 0, 1);
  button(tr("y+ (←)"), "y_plus", 1, +1, 1, 0);
  button(tr("y− (→)"), "y_minus", 1, -1, 1, 2);
  button(tr("x− (↓)"), "x_minus", 0, -1, 2, 1);
  button(tr("z+ (Page Up)"), "z_plus", 2, +1, 0, 3);
  button(tr("z− (Page Down)"), "z_minus", 2, -1, 2, 3);
  button(tr("r+"), "r_plus", 3, +1, 0, 4);
  button(tr("r−"), "r_minus", 3, -1, 2, 4);
  auto* step_row = new QHBoxLayout;
  const std::pair<const char*, double> choices[] = {
      {"step_10", 10.0}, {"step_1", 1.0}, {"step_0.1", 0.1}};
  for (const auto& [name, mm] : choices) {
    auto* r = new QRadioButton(tr("%1 mm").arg(mm));
    r->setObjectName(name);
    r->setFocusPolicy(Qt::NoFocus);
    r->setProperty("mm", mm);
    steps_->addButton(r);
    step_row->addWidget(r);
    r->setChecked(mm == 1.0);
  }
  position_ = new QLabel;
  position_->setObjectName("position");
  status_ = new QLabel;
  status_->setWordWrap(true);
  auto* v = new QVBoxLayout(this);
  v->addLayout(step_row);
  v->addLayout(grid);
  v->addWidget(position_);
  v->addWidget(status_);
}

double JogPad::step() const {
  return steps_->checkedButton()->property("mm").toDouble();
}

void JogPad::jog(int axis, int sign) {
  status_->clear();
  if (wizard_.with_arm(status_, [&] { wizard_.state().probe->step(axis, sign * step()); })) {
    show_position();
    emit moved();
  }
}

void JogPad::show_position() {
  wizard_.with_arm(status_, [&] {
    const Eigen::Vector3d p = wizard_.state().probe->at();
    position_->setText(tr("tip at x %1, y %2, z %3 mm")
                           .arg(p.x(), 0, 'f', 2)
                           .arg(p.y(), 0, 'f', 2)
                           .arg(p.z(), 0, 'f', 2));
  });
}

void JogPad::keyPressEvent(QKeyEvent* e) {
  switch (e->key()) {
    case Qt::Key_Up:
      jog(0, +1);
      break;
    case Qt::Key_Down:
      jog(0, -1);
      break;
    case Qt::Key_Left:
      jog(1, +1);
      break;
    case Qt::Key_Right:
      jog(1, -1);
      break;
    case Qt::Key_PageUp:
      jog(2, +1);
      break;
    case Qt::Key_PageDown:
      jog(2, -1);
      break;
    default:
      QWidget::keyPressEvent(e);
      return;
  }
  e->accept();
}

}  // namespace suiboku::ui
