// Piecewise-linear interpolation through a table of entries sorted by their x, held at its ends
// (the brush's width law read either way, the brush lag's table):
//   interpolate_held(table, x, x_of, y_of)   y at x between the entries whose x bracket it; the
//                                            first entry's y at or below the table, the last's at
//                                            or above. `table` holds at least one entry, x_of
//                                            strictly increasing along it.
#pragma once

#include <algorithm>
#include <vector>

namespace suiboku {

template <class Entry, class XOf, class YOf>
double interpolate_held(const std::vector<Entry>& table, double x, XOf x_of, YOf y_of) {
  if (!(x > x_of(table.front()))) return y_of(table.front());
  if (!(x < x_of(table.back()))) return y_of(table.back());
  const auto hi = std::upper_bound(table.begin(), table.end(), x,
                                   [&](double v, const Entry& e) { return v < x_of(e); });
  const Entry& a = *(hi - 1);
  const Entry& b = *hi;
  const double f = (x - x_of(a)) / (x_of(b) - x_of(a));
  return y_of(a) + f * (y_of(b) - y_of(a));
}

}  // namespace suiboku
