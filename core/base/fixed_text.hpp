// A number as text with a fixed count of decimals, for messages ("tilt 1.25°, residual 0.03 mm").
#pragma once

#include <sstream>
#include <string>

namespace suiboku {

inline std::string fixed_text(double value, int decimals = 2) {
  std::ostringstream s;
  s.precision(decimals);
  s << std::fixed << value;
  return s.str();
}

}  // namespace suiboku
