// Widgets built from core's option declarations (core/base/option_spec.hpp): the range, the
// default, the scaling and the label come from the option, never from the widget. A slider's
// integer positions are whole steps of the option (μ in percent, λ in twelfths, T_dip in tenths
// of a second).
#pragma once

#include <QSlider>
#include <QString>

#include "core/base/option_spec.hpp"

namespace suiboku::ui {

// A horizontal slider over the option's range, at its default, named by the option's key.
QSlider* option_slider(const OptionSpec& option, QWidget* parent = nullptr);
float option_value(const QSlider& slider, const OptionSpec& option);
// Moves the slider to the position nearest `value` (clamped to the range by the slider).
void set_option_value(QSlider& slider, const OptionSpec& option, float value);
// The option's label, translated (context "suiboku::OptionSpec").
QString option_label(const OptionSpec& option);

}  // namespace suiboku::ui
