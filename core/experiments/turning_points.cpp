#include "core/experiments/turning_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/base/error.hpp"
#include "core/vectorize/vectorize.hpp"

namespace suiboku {

std::vector<Eigen::Vector2d> turning_point_curve(double segment_mm) {
  std::vector<Eigen::Vector2d> v{Eigen::Vector2d::Zero()};
  double heading = 0.0;
  v.push_back(v.back() + segment_mm * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
  for (std::size_t k = 0; k < kTurningAnglesDeg.size(); ++k) {
    const double turn = (180.0 - kTurningAnglesDeg[k]) * std::numbers::pi / 180.0;
    // Each turn the way that keeps the curve heading across the sheet (left on a tie).
    heading += std::abs(heading + turn) <= std::abs(heading - turn) ? turn : -turn;
    v.push_back(v.back() + segment_mm * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
  }
  Eigen::Vector2d lo = v[0], hi = v[0];
  for (const auto& p : v) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  for (auto& p : v) p -= 0.5 * (lo + hi);
  return v;
}

namespace {

// The point `arc` along the polyline from its point at arc length s0 (clamped to the ends).
Eigen::Vector2d point_at(const std::vector<Eigen::Vector2d>& p, const std::vector<double>& s,
                         double at) {
  at = std::clamp(at, 0.0, s.back());
  const std::size_t i = static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(1, std::lower_bound(s.begin(), s.end(), at) - s.begin()));
  const double len = s[i] - s[i - 1];
  const double u = len > 0.0 ? (at - s[i - 1]) / len : 0.0;
  return p[i - 1] + u * (p[i] - p[i - 1]);
}

// The pieces as one polyline: from the piece end nearest `start`, each next piece the one whose
// end is where the line so far ends (the split's pieces share their corner pixels).
Polyline2D joined_in_order(std::vector<Polyline2D> pieces, const Eigen::Vector2f& start) {
  const auto error = [&] {
    return Error("the drawn curve came back as " + std::to_string(pieces.size()) +
                 " lines that do not join into one");
  };
  const auto nearest_end = [&](const Eigen::Vector2f& p, float& distance) {
    std::size_t best = pieces.size();
    bool reversed = false;
    distance = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < pieces.size(); ++i)
      for (const bool back : {false, true}) {
        const auto& pts = pieces[i].points;
        const float d = ((back ? pts.back() : pts.front()) - p).norm();
        if (!pieces[i].closed && d < distance) {
          distance = d;
          best = i;
          reversed = back;
        }
      }
    if (best < pieces.size() && reversed)
      std::reverse(pieces[best].points.begin(), pieces[best].points.end());
    return best;
  };
  float distance = 0.0f;
  std::size_t next = nearest_end(start, distance);
  if (next == pieces.size()) throw error();
  Polyline2D line = pieces[next];
  pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(next));
  while (!pieces.empty()) {
    next = nearest_end(line.points.back(), distance);
    if (next == pieces.size() || distance > 0.5f) throw error();
    line.points.insert(line.points.end(), pieces[next].points.begin() + 1,
                       pieces[next].points.end());
    pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(next));
  }
  return line;
}

}  // namespace

std::vector<Eigen::Vector2d> DrawnCurve::mm() const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(px.points.size());
  for (const Eigen::Vector2f& p : px.points) out.push_back(to_mm(p.cast<double>()));
  return out;
}

DrawnCurve extract_drawn_curve(const std::vector<Eigen::Vector2d>& polyline, double px_per_mm,
                               int width_px) {
  if (polyline.size() < 2 || !(px_per_mm > 0.0) || width_px < 1)
    throw Error("a drawn curve needs two or more points, a positive scale and width");
  Eigen::Vector2d lo = polyline.front(), hi = polyline.front();
  for (const Eigen::Vector2d& p : polyline) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double pad_px = 8.0 + 2.0 * width_px;  // paper round the line, so no ink meets the border
  DrawnCurve out;
  out.px_per_mm = px_per_mm;
  out.origin_mm = lo - Eigen::Vector2d::Constant(pad_px / px_per_mm);
  const Eigen::Vector2d extent = (hi - lo) * px_per_mm + Eigen::Vector2d::Constant(2.0 * pad_px);
  cv::Mat drawing(static_cast<int>(std::ceil(extent.y())), static_cast<int>(std::ceil(extent.x())),
                  CV_8UC1, cv::Scalar(255));
  // OpenCV's pixel (c, r) is centred on (c, r); the vectorizer's on (c + 0.5, r + 0.5). The
  // vertices in 1/256 px (cv::polylines' shift), so the turning points stay where they are.
  constexpr int kShift = 8;
  std::vector<cv::Point> points;
  for (const Eigen::Vector2d& p : polyline) {
    const Eigen::Vector2d q = ((p - out.origin_mm) * px_per_mm).array() - 0.5;
    points.emplace_back(static_cast<int>(std::lround(q.x() * (1 << kShift))),
                        static_cast<int>(std::lround(q.y() * (1 << kShift))));
  }
  cv::polylines(drawing, points, false, cv::Scalar(0), width_px, cv::LINE_8, kShift);
  const Eigen::Vector2d start = (polyline.front() - out.origin_mm) * px_per_mm;
  out.px = joined_in_order(vectorize(drawing), start.cast<float>());
  return out;
}

std::vector<double> measured_angles_deg(const std::vector<Eigen::Vector2d>& line,
                                        const std::vector<Eigen::Vector2d>& turning, double arm) {
  std::vector<double> out;
  if (line.size() < 2) return std::vector<double>(turning.size(), std::nan(""));
  std::vector<double> s{0.0};
  for (std::size_t i = 1; i < line.size(); ++i)
    s.push_back(s.back() + (line[i] - line[i - 1]).norm());
  for (const Eigen::Vector2d& t : turning) {
    // The centre line's nearest point to the turning point, on its segments.
    double best = std::numeric_limits<double>::infinity(), at = 0.0;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const Eigen::Vector2d ab = line[i + 1] - line[i];
      const double u =
          std::clamp((t - line[i]).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
      const double d = (t - (line[i] + u * ab)).norm();
      if (d < best) {
        best = d;
        at = s[i] + u * (s[i + 1] - s[i]);
      }
    }
    if (best > arm) {
      out.push_back(std::nan(""));
      continue;
    }
    const Eigen::Vector2d c = point_at(line, s, at);
    const Eigen::Vector2d a = point_at(line, s, at - arm) - c, b = point_at(line, s, at + arm) - c;
    const double cosine = a.dot(b) / std::max(a.norm() * b.norm(), 1e-18);
    out.push_back(std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi);
  }
  return out;
}

}  // namespace suiboku
