#include "core/base/polyline2d.hpp"

#include <algorithm>
#include <limits>

namespace suiboku {

float polyline_length(const Polyline2D& line) {
  float length = 0.0f;
  for (std::size_t i = 1; i < line.points.size(); ++i)
    length += (line.points[i] - line.points[i - 1]).norm();
  if (line.closed && line.points.size() > 2)
    length += (line.points.front() - line.points.back()).norm();
  return length;
}

Polyline2D sub_polyline(const Polyline2D& line, float from, float to) {
  Polyline2D out;
  if (line.points.empty()) return out;
  from = std::max(from, 0.0f);
  float walked = 0.0f;
  for (std::size_t i = 1; i < line.points.size() && walked < to; ++i) {
    const Eigen::Vector2f a = line.points[i - 1], b = line.points[i];
    const float len = (b - a).norm();
    const float next = walked + len;
    if (next >= from && len > 0.0f) {
      if (out.points.empty()) out.points.push_back(a + ((from - walked) / len) * (b - a));
      out.points.push_back(next <= to ? b : Eigen::Vector2f(a + ((to - walked) / len) * (b - a)));
    }
    walked = next;
  }
  if (out.points.empty()) out.points.push_back(from > 0.0f ? line.points.back() : line.points[0]);
  return out;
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

double distance_to_path(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& points) {
  double best =
      points.size() == 1 ? (p - points[0]).norm() : std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d ab = points[i + 1] - points[i];
    const double u =
        std::clamp((p - points[i]).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
    best = std::min(best, (p - (points[i] + u * ab)).norm());
  }
  return best;
}

}  // namespace suiboku
