#include "core/polyline2d.hpp"

namespace suiboku {

float polyline_length(const Polyline2D& line) {
  float length = 0.0f;
  for (std::size_t i = 1; i < line.points.size(); ++i)
    length += (line.points[i] - line.points[i - 1]).norm();
  if (line.closed && line.points.size() > 2)
    length += (line.points.front() - line.points.back()).norm();
  return length;
}

}  // namespace suiboku
