#include "core/strokes/thickness.hpp"

#include <cmath>

namespace suiboku {

std::vector<float> stroke_thickness(int n, const Thickness& t, float gamma) {
  std::vector<float> out;
  if (n <= 0) return out;
  out.reserve(static_cast<std::size_t>(n));
  const double nd = n;
  for (int i = 1; i <= n; ++i) {
    const double u = 2.0 * i < nd ? 2.0 * i / nd : 2.0 * (n - i) / nd;
    const double w = std::pow(u, gamma);
    out.push_back(static_cast<float>((1.0 - w) * t.t_min + w * t.t_max));
  }
  return out;
}

}  // namespace suiboku
