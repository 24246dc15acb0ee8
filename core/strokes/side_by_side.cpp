#include "core/strokes/side_by_side.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/error.hpp"

namespace suiboku {

std::vector<Eigen::Vector2f> sample_polyline(const Polyline2D& line, float step) {
  std::vector<Eigen::Vector2f> out;
  if (line.points.empty()) return out;
  std::vector<Eigen::Vector2f> pts = line.points;
  if (line.closed && pts.size() > 2) pts.push_back(pts.front());
  out.push_back(pts.front());
  float carry = 0.0f;  // length walked since the last sample
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Eigen::Vector2f a = pts[i - 1], d = pts[i] - pts[i - 1];
    const float len = d.norm();
    float t = step - carry;
    for (; t <= len; t += step) out.push_back(a + (t / len) * d);
    carry = len - (t - step);
  }
  if (!line.closed && (out.back() - pts.back()).norm() > 1e-3f) out.push_back(pts.back());
  return out;
}

SideBySideGrid::SideBySideGrid(float distance_px, int width_px, int height_px)
    : distance_px_(distance_px),
      cols_(std::max(1, static_cast<int>(std::ceil(static_cast<float>(width_px) / distance_px)))),
      rows_(std::max(1, static_cast<int>(std::ceil(static_cast<float>(height_px) / distance_px)))),
      cells_(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_)) {
  if (!(distance_px > 0.0f)) throw Error("SideBySideGrid: the distance must be positive");
}

std::size_t SideBySideGrid::cell_of(const Eigen::Vector2f& p) const {
  const int cx = std::clamp(static_cast<int>(std::floor(p.x() / distance_px_)), 0, cols_ - 1);
  const int cy = std::clamp(static_cast<int>(std::floor(p.y() / distance_px_)), 0, rows_ - 1);
  return static_cast<std::size_t>(cy) * static_cast<std::size_t>(cols_) +
         static_cast<std::size_t>(cx);
}

void SideBySideGrid::add(std::size_t id, const Polyline2D& line) {
  if (id >= counts_.size()) counts_.resize(id + 1, 0), ends_.resize(id + 1);
  const std::vector<Eigen::Vector2f> samples = sample_polyline(line);
  counts_[id] = samples.size();
  if (!line.closed && !line.points.empty()) ends_[id] = {line.points.front(), line.points.back()};
  for (const Eigen::Vector2f& p : samples) cells_[cell_of(p)].push_back({p, id});
}

bool SideBySideGrid::near_ends(std::size_t id, const Eigen::Vector2f& p) const {
  return std::any_of(ends_[id].begin(), ends_[id].end(),
                     [&](const Eigen::Vector2f& e) { return (e - p).norm() <= distance_px_; });
}

std::vector<std::size_t> SideBySideGrid::run_beside(const Polyline2D& line) const {
  std::vector<std::size_t> run(counts_.size(), 0);
  std::vector<std::size_t> seen(counts_.size(), SIZE_MAX);  // last sample that counted for id
  const std::vector<Eigen::Vector2f> samples = sample_polyline(line);
  const std::vector<Eigen::Vector2f> own_ends =
      line.closed || line.points.empty()
          ? std::vector<Eigen::Vector2f>{}
          : std::vector<Eigen::Vector2f>{line.points.front(), line.points.back()};
  const float d2 = distance_px_ * distance_px_;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const Eigen::Vector2f p = samples[s];
    if (std::any_of(own_ends.begin(), own_ends.end(),
                    [&](const Eigen::Vector2f& e) { return (e - p).norm() <= distance_px_; }))
      continue;
    const int cx = static_cast<int>(std::floor(p.x() / distance_px_));
    const int cy = static_cast<int>(std::floor(p.y() / distance_px_));
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, rows_ - 1); ++y)
      for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, cols_ - 1); ++x)
        for (const Sample& q :
             cells_[static_cast<std::size_t>(y) * static_cast<std::size_t>(cols_) +
                    static_cast<std::size_t>(x)]) {
          if (seen[q.id] == s || (q.p - p).squaredNorm() > d2 || near_ends(q.id, p)) continue;
          seen[q.id] = s;
          ++run[q.id];
        }
  }
  return run;
}

bool SideBySideGrid::beside_any(const Eigen::Vector2f& p) const {
  const int cx = static_cast<int>(std::floor(p.x() / distance_px_));
  const int cy = static_cast<int>(std::floor(p.y() / distance_px_));
  const float d2 = distance_px_ * distance_px_;
  for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, rows_ - 1); ++y)
    for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, cols_ - 1); ++x)
      for (const Sample& q : cells_[static_cast<std::size_t>(y) * static_cast<std::size_t>(cols_) +
                                    static_cast<std::size_t>(x)])
        if ((q.p - p).squaredNorm() <= d2 && !near_ends(q.id, p)) return true;
  return false;
}

std::pair<float, float> SideBySideGrid::end_runs_beside(const Polyline2D& line) const {
  const std::vector<Eigen::Vector2f> samples = sample_polyline(line);
  const float length = polyline_length(line);
  std::size_t lead = 0, trail = 0;
  while (lead < samples.size() && beside_any(samples[lead])) ++lead;
  if (lead == samples.size()) return {length, length};
  while (beside_any(samples[samples.size() - 1 - trail])) ++trail;
  // Samples lie one pixel apart: a run ends at the first sample that is not beside.
  return {std::min(static_cast<float>(lead), length), std::min(static_cast<float>(trail), length)};
}

bool is_side_by_side(std::size_t run, std::size_t samples_a, std::size_t samples_b,
                     const SideBySideOptions& options) {
  const std::size_t shorter = std::min(samples_a, samples_b);
  return shorter > 0 &&
         static_cast<float>(run) > options.min_fraction * static_cast<float>(shorter);
}

std::vector<std::pair<std::size_t, std::size_t>> side_by_side_pairs(
    const std::vector<Polyline2D>& lines, float mm_per_px, const SideBySideOptions& options) {
  float w = 1.0f, h = 1.0f;
  for (const Polyline2D& l : lines)
    for (const Eigen::Vector2f& p : l.points)
      w = std::max(w, p.x() + 1), h = std::max(h, p.y() + 1);
  SideBySideGrid grid(options.distance_mm / mm_per_px, static_cast<int>(w), static_cast<int>(h));
  for (std::size_t i = 0; i < lines.size(); ++i) grid.add(i, lines[i]);
  std::vector<std::vector<std::size_t>> run(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) run[i] = grid.run_beside(lines[i]);
  // The run is measured on the shorter stroke of each pair.
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < lines.size(); ++i)
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      const std::size_t ni = grid.samples_of(i), nj = grid.samples_of(j);
      const std::size_t r = ni <= nj ? run[i][j] : run[j][i];
      if (is_side_by_side(r, ni, nj, options)) pairs.emplace_back(i, j);
    }
  return pairs;
}

}  // namespace suiboku
