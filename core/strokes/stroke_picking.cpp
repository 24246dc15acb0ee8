#include "core/strokes/stroke_picking.hpp"

#include <algorithm>
#include <limits>

namespace suiboku {
namespace {

float segment_distance(const Eigen::Vector2f& p, const Eigen::Vector2f& a,
                       const Eigen::Vector2f& b) {
  const Eigen::Vector2f ab = b - a;
  const float len2 = ab.squaredNorm();
  const float t = len2 > 0.0f ? std::clamp((p - a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
  return (a + t * ab - p).norm();
}

}  // namespace

float distance_to_stroke(const Polyline2D& shape, const Eigen::Vector2f& p) {
  const auto& q = shape.points;
  if (q.empty()) return std::numeric_limits<float>::infinity();
  if (q.size() == 1) return (q[0] - p).norm();
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t i = 1; i < q.size(); ++i)
    best = std::min(best, segment_distance(p, q[i - 1], q[i]));
  if (shape.closed && q.size() > 2) best = std::min(best, segment_distance(p, q.back(), q.front()));
  return best;
}

std::optional<std::uint64_t> preferred_hit(const StrokeSet& set, const Eigen::Vector2f& point,
                                           float tolerance_px, const HitPreference& pref) {
  // The distance, less a head start for being picked and for not being a speck: a preferred
  // stroke wins when it is nearly as near, a plainly nearer one still wins.
  std::optional<std::uint64_t> hit;
  float best = std::numeric_limits<float>::infinity();
  const float head_start = pref.head_start * tolerance_px;
  for (const Stroke& s : set.strokes) {
    const float d = distance_to_stroke(s.shape, point);
    if (!(d <= tolerance_px)) continue;
    const float score = d - (s.picked ? head_start : 0.0f) -
                        (polyline_length(s.shape) >= pref.speck_px ? head_start : 0.0f);
    if (score < best) {
      best = score;
      hit = s.id;
    }
  }
  return hit;
}

}  // namespace suiboku
