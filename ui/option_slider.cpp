#include "ui/option_slider.hpp"

namespace suiboku::ui {

QSlider* option_slider(const OptionRange& range, QWidget* parent) {
  auto* s = new QSlider(Qt::Horizontal, parent);
  s->setRange(range.min_position(), range.max_position());
  s->setValue(range.position(range.default_value));
  return s;
}

float option_value(const QSlider& slider, const OptionRange& range) {
  return range.value(slider.value());
}

void set_option_value(QSlider& slider, const OptionRange& range, float value) {
  slider.setValue(range.position(value));
}

}  // namespace suiboku::ui
