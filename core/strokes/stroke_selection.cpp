#include "core/strokes/stroke_selection.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/base/error.hpp"

namespace suiboku {

float line_strength(const Polyline2D& line, const cv::Mat& drawing, int radius_px) {
  if (drawing.type() != CV_8UC1) throw Error("line_strength needs a CV_8UC1 drawing");
  if (line.points.empty()) return 0.0f;
  double sum = 0.0;
  for (const Eigen::Vector2f& p : line.points) {
    const int cx = static_cast<int>(std::floor(p.x())), cy = static_cast<int>(std::floor(p.y()));
    int darkest = 255;
    for (int y = std::max(cy - radius_px, 0); y <= std::min(cy + radius_px, drawing.rows - 1); ++y)
      for (int x = std::max(cx - radius_px, 0); x <= std::min(cx + radius_px, drawing.cols - 1);
           ++x)
        darkest = std::min(darkest, static_cast<int>(drawing.at<uchar>(y, x)));
    sum += (255 - darkest) / 255.0;
  }
  return static_cast<float>(sum / static_cast<double>(line.points.size()));
}

float selection_score(const Stroke& stroke, float mm_per_px, const SelectionOptions& options) {
  const float length_mm = polyline_length(stroke.shape) * mm_per_px;
  if (length_mm < options.min_length_mm) return 0.0f;
  return length_mm * stroke.salience * stroke.salience;
}

void select_strokes(StrokeSet& set, float mm_per_px, const SelectionOptions& options) {
  if (!(options.detail >= kMinDetail && options.detail <= kMaxDetail))
    throw Error("stroke selection: detail must lie in [0, 1]");
  if (!(mm_per_px > 0.0f)) throw Error("stroke selection: the paper scale must be positive");
  float w = 1.0f, h = 1.0f;
  for (const Stroke& s : set.strokes)
    for (const Eigen::Vector2f& p : s.shape.points)
      w = std::max(w, p.x() + 1.0f), h = std::max(h, p.y() + 1.0f);
  SideBySideGrid grid(options.clearance.distance_mm / mm_per_px, static_cast<int>(w),
                      static_cast<int>(h));
  std::vector<std::size_t> inside;
  for (std::size_t i = 0; i < set.strokes.size(); ++i) {
    Stroke& s = set.strokes[i];
    if (s.origin == StrokeOrigin::Drawn) continue;
    s.picked = s.region == Region::Outside;
    if (s.picked)
      grid.add(i, s.shape);
    else
      inside.push_back(i);
  }
  if (options.detail <= 0.0f) return;
  std::vector<float> score(set.strokes.size(), 0.0f);
  for (const std::size_t i : inside) score[i] = selection_score(set.strokes[i], mm_per_px, options);
  // One fixed order (score, then position in the set), whatever the detail.
  std::stable_sort(inside.begin(), inside.end(),
                   [&](std::size_t a, std::size_t b) { return score[a] > score[b]; });
  const float threshold = std::pow(options.score_sparse_mm, 1.0f - options.detail) *
                          std::pow(options.score_rich_mm, options.detail);
  const auto cap =
      static_cast<std::size_t>(std::ceil(options.detail * static_cast<float>(options.max_inside)));
  std::size_t taken = 0;
  for (const std::size_t i : inside) {
    if (taken >= cap || score[i] <= 0.0f || score[i] < threshold) break;
    Stroke& s = set.strokes[i];
    const std::vector<std::size_t> run = grid.run_beside(s.shape);
    const std::size_t own = sample_polyline(s.shape).size();
    bool beside = false;
    for (std::size_t j = 0; j < run.size() && !beside; ++j)
      beside = run[j] > 0 && is_side_by_side(run[j], own, grid.samples_of(j), options.clearance);
    if (beside) continue;
    s.picked = true;
    grid.add(i, s.shape);
    ++taken;
  }
}

}  // namespace suiboku
