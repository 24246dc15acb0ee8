#include "ui/option_slider.hpp"

#include <QCoreApplication>
#include <string>

namespace suiboku::ui {

QSlider* option_slider(const OptionSpec& option, QWidget* parent) {
  const OptionRange& range = option.range;
  auto* s = new QSlider(Qt::Horizontal, parent);
  s->setObjectName(QString::fromUtf8(option.key.data(), static_cast<qsizetype>(option.key.size())));
  s->setRange(range.min_position(), range.max_position());
  s->setValue(range.position(range.default_value));
  return s;
}

float option_value(const QSlider& slider, const OptionSpec& option) {
  return option.range.value(slider.value());
}

void set_option_value(QSlider& slider, const OptionSpec& option, float value) {
  slider.setValue(option.range.position(value));
}

QString option_label(const OptionSpec& option) {
  const std::string label(option.label);
  return QCoreApplication::translate("suiboku::OptionSpec", label.c_str());
}

}  // namespace suiboku::ui
