#include "core/base/polyline2d.hpp"

namespace suiboku {

float polyline_length(const Polyline2D& line) {
  float length = 0.0f;
  for (std::size_t i = 1; i < line.points.size(); ++i)
    length += (line.points[i] - line.points[i - 1]).norm();
  if (line.closed && line.points.size() > 2)
    length += (line.points.front() - line.points.back()).norm();
  return length;
}

Eigen::Vector2f snap_to_points(const std::vector<Polyline2D>& lines, const Eigen::Vector2f& p,
                               float tolerance) {
  float best = tolerance;
  Eigen::Vector2f out = p;
  for (const Polyline2D& l : lines)
    for (const auto& q : l.points)
      if (const float d = (q - p).norm(); d < best) best = d, out = q;
  return out;
}

}  // namespace suiboku
