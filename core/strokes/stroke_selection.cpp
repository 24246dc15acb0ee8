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

namespace {

// conflict[i][j]: strokes i and j may not both be picked (side by side at the clearance, or by
// the statistics' own rule).
std::vector<std::vector<char>> conflicts(const StrokeSet& set, float mm_per_px,
                                         const SelectionOptions& o) {
  std::vector<Polyline2D> shapes;
  for (const Stroke& s : set.strokes) shapes.push_back(s.shape);
  std::vector<std::vector<char>> c(shapes.size(), std::vector<char>(shapes.size(), 0));
  for (const SideBySideOptions& rule : {o.clearance, o.side_by_side})
    for (const auto& [a, b] : side_by_side_pairs(shapes, mm_per_px, rule)) c[a][b] = c[b][a] = 1;
  return c;
}

}  // namespace

void select_strokes(StrokeSet& set, float mm_per_px, const SelectionOptions& options) {
  if (!(options.detail >= kMinDetail && options.detail <= kMaxDetail))
    throw Error("stroke selection: detail must lie in [0, 1]");
  if (!(mm_per_px > 0.0f)) throw Error("stroke selection: the paper scale must be positive");
  std::vector<std::size_t> inside, picked;
  for (std::size_t i = 0; i < set.strokes.size(); ++i) {
    Stroke& s = set.strokes[i];
    if (s.origin == StrokeOrigin::Drawn) {
      if (s.picked) picked.push_back(i);
      continue;
    }
    s.picked = s.region == Region::Outside;
    if (s.picked)
      picked.push_back(i);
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
  const auto least = static_cast<std::size_t>(
      std::floor(options.detail * static_cast<float>(options.floor_inside)));
  const std::vector<std::vector<char>> conflict = conflicts(set, mm_per_px, options);
  std::size_t taken = 0;
  for (const std::size_t i : inside) {
    if (taken >= cap || score[i] <= 0.0f) break;
    // Below S(detail), the drawing's own best lines still make up the floor, down to S(1).
    const bool below_floor = taken < least && score[i] >= options.score_rich_mm;
    if (score[i] < threshold && !below_floor) break;
    if (std::any_of(picked.begin(), picked.end(), [&](std::size_t j) { return conflict[i][j]; }))
      continue;
    set.strokes[i].picked = true;
    picked.push_back(i);
    ++taken;
  }
}

}  // namespace suiboku
