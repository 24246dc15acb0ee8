// A numeric option's range, default and resolution, published next to its options struct so
// that the widgets that edit it, the validation that checks it and the defaults that start it
// come from one table (the GUI builds its sliders from these; docs/design.md lists them).
//
//   position(v) = round(v · steps_per_unit)   an integer slider's position for a value
//   value(p)    = p / steps_per_unit          the value of a position (twelfths, tenths, …)
// The range is closed: [min, max].
#pragma once

#include <cmath>

namespace suiboku {

// Doubles, so that one range serves a slider's fractions and a seed's 2³²; an options struct's
// float member takes its default rounded once.
struct OptionRange {
  double min = 0.0, max = 0.0, default_value = 0.0, steps_per_unit = 1.0;

  constexpr bool contains(double v) const { return v >= min && v <= max; }
  int position(double v) const { return static_cast<int>(std::lround(v * steps_per_unit)); }
  float value(int position) const {
    return static_cast<float>(static_cast<double>(position) / steps_per_unit);
  }
  int min_position() const { return position(min); }
  int max_position() const { return position(max); }
};

}  // namespace suiboku
