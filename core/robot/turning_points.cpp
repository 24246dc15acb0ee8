#include "core/robot/turning_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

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

}  // namespace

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
