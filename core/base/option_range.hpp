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

struct OptionRange {
  float min = 0.0f, max = 0.0f, default_value = 0.0f, steps_per_unit = 1.0f;

  constexpr bool contains(float v) const { return v >= min && v <= max; }
  int position(float v) const { return static_cast<int>(std::lround(v * steps_per_unit)); }
  float value(int position) const { return static_cast<float>(position) / steps_per_unit; }
  int min_position() const { return position(min); }
  int max_position() const { return position(max); }
};

}  // namespace suiboku
