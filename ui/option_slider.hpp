// Sliders built from core's option tables (core/base/option_range.hpp): the range, the default
// and the scaling come from the options struct's published OptionRange, never from the widget.
// A slider's integer positions are whole steps of the option (μ in percent, λ in twelfths,
// T_dip in tenths of a second).
#pragma once

#include <QSlider>

#include "core/base/option_range.hpp"

namespace suiboku::ui {

// A horizontal slider over the range, at its default.
QSlider* option_slider(const OptionRange& range, QWidget* parent = nullptr);
float option_value(const QSlider& slider, const OptionRange& range);
// Moves the slider to the position nearest `value` (clamped to the range by the slider).
void set_option_value(QSlider& slider, const OptionRange& range, float value);

}  // namespace suiboku::ui
