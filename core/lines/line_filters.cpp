#include "core/lines/line_filters.hpp"

#include <algorithm>

namespace suiboku {

float image_length(const Polyline& line) {
  float len = 0.0f;
  for (std::size_t i = 0; i + 1 < line.image.size(); ++i)
    len += (line.image[i + 1] - line.image[i]).norm();
  if (line.closed && line.image.size() > 2) len += (line.image.front() - line.image.back()).norm();
  return len;
}

void remove_short_polylines(LineSet& lines, float min_length_px, LineTypeSet types) {
  std::erase_if(lines.polylines, [&](const Polyline& p) {
    return types.has(p.type) && image_length(p) < min_length_px;
  });
}

void remove_hidden_polylines(LineSet& lines) {
  std::erase_if(lines.polylines, [](const Polyline& p) { return !p.visible; });
}

void make_opaque(LineSet& lines) {
  for (Polyline& p : lines.polylines) std::fill(p.strength.begin(), p.strength.end(), 1.0f);
}

}  // namespace suiboku
