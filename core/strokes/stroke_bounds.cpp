#include "core/strokes/stroke_bounds.hpp"

#include <algorithm>
#include <sstream>

#include "core/base/error.hpp"

namespace suiboku {

void check_stroke_bounds(const StrokeSet& set, int width_px, int height_px,
                         const std::string& source) {
  if (set.strokes.size() > kMaxStrokes)
    throw field_error(source, "strokes", "more than " + std::to_string(kMaxStrokes) + " strokes");
  const float margin = kStrokeMarginFraction * static_cast<float>(std::max(width_px, height_px));
  std::size_t total = 0;
  for (std::size_t i = 0; i < set.strokes.size(); ++i) {
    const Stroke& s = set.strokes[i];
    const std::string field =
        "strokes.items[" + std::to_string(i) + "] (stroke " + std::to_string(s.id) + ")";
    const std::size_t n = s.shape.points.size();
    if (n < 2) throw field_error(source, field, "a stroke needs at least 2 points");
    if (n > kMaxStrokePoints)
      throw field_error(source, field, "more than " + std::to_string(kMaxStrokePoints) + " points");
    total += n;
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2f& p = s.shape.points[k];
      if (p.allFinite() && p.x() >= -margin && p.y() >= -margin &&
          p.x() <= static_cast<float>(width_px) + margin &&
          p.y() <= static_cast<float>(height_px) + margin)
        continue;
      std::ostringstream m;
      m << "point " << k << " (" << p.x() << ", " << p.y() << ") lies outside the " << width_px
        << "x" << height_px << " image beyond its margin of " << margin << " px";
      throw field_error(source, field, m.str());
    }
  }
  if (total > kMaxPaintingPoints)
    throw field_error(source, "strokes",
                      "more than " + std::to_string(kMaxPaintingPoints) + " points in all");
}

PaintingFrame painting_frame(const StrokeSet& set, int width_px, int height_px) {
  if (width_px <= 0 || height_px <= 0) throw Error("the image to place on the paper is empty");
  PaintingFrame f;
  f.centre_px = {0.5 * width_px, 0.5 * height_px};
  f.half_extent_px = f.centre_px;
  for (const Stroke& s : set.strokes)
    if (s.picked)
      for (const Eigen::Vector2f& p : s.shape.points)
        f.half_extent_px = f.half_extent_px.cwiseMax((p.cast<double>() - f.centre_px).cwiseAbs());
  return f;
}

}  // namespace suiboku
