#include "core/robot/brush_lag.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/base/piecewise_linear.hpp"

namespace suiboku {

double BrushLag::lag_at(double descent_mm) const {
  if (descent_mm < 0.0) return 0.0;
  if (table.empty()) return std::max(0.0, lag_mm + lag_per_mm * descent_mm);
  using Entry = std::pair<double, double>;
  return std::max(0.0, interpolate_held(
                           table, descent_mm, [](const Entry& e) { return e.first; },
                           [](const Entry& e) { return e.second; }));
}

bool BrushLag::none() const {
  if (table.empty()) return lag_mm <= 0.0 && lag_per_mm <= 0.0;
  return std::all_of(table.begin(), table.end(), [](const auto& e) { return e.second <= 0.0; });
}

Eigen::Vector2d steady_lag(double lag_mm, double relax_mm, double handle_radius_mm) {
  if (!std::isfinite(handle_radius_mm)) return {-lag_mm, 0.0};
  const double q = relax_mm / handle_radius_mm, k = 1.0 / (1.0 + q * q);
  return {-lag_mm * k, lag_mm * q * k};
}

std::vector<Eigen::Vector2d> contact_path(const std::vector<Eigen::Vector2d>& handle,
                                          const std::vector<double>& descent, const BrushLag& lag) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(handle.size());
  Eigen::Vector2d l = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < handle.size(); ++i) {
    if (i == 0 || descent[i] < 0.0 || descent[i - 1] < 0.0) {
      l.setZero();  // set down (or off the paper): the hairs hang straight
    } else {
      const Eigen::Vector2d d = handle[i] - handle[i - 1];
      const double ds = d.norm();
      if (ds > 1e-12) {
        const Eigen::Vector2d t = d / ds;
        const double ell = lag.lag_at(0.5 * (descent[i] + descent[i - 1]));
        const double sigma = lag.relax_ratio * ell;
        l = sigma > 1e-9 ? Eigen::Vector2d(-ell * t + (l + ell * t) * std::exp(-ds / sigma))
                         : Eigen::Vector2d(-ell * t);
      }
    }
    out.push_back(handle[i] + l);
  }
  return out;
}

namespace {

Eigen::Vector2d left_normal(const Eigen::Vector2d& t) {
  return {-t.y(), t.x()};
}

// Signed curvature of the circle through a, b, c (0 when they are collinear or coincide).
double curvature(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - b;
  const double denom = u.norm() * v.norm() * (c - a).norm();
  if (denom < 1e-12) return 0.0;
  return 2.0 * (u.x() * v.y() - u.y() * v.x()) / denom;
}

// The index whose arc length from `i` along the path is at least `arc` (forwards or backwards),
// clamped to the ends.
std::size_t index_at_arc(const std::vector<double>& s, std::size_t i, double arc, bool forward) {
  if (forward) {
    std::size_t j = i;
    while (j + 1 < s.size() && s[j] - s[i] < arc) ++j;
    return j;
  }
  std::size_t j = i;
  while (j > 0 && s[i] - s[j] < arc) --j;
  return j;
}

// The turn (radians) of the target at each sample, seen over one lag on either side.
std::vector<double> turning(const std::vector<Eigen::Vector2d>& p, const std::vector<double>& s,
                            const std::vector<double>& ell) {
  std::vector<double> out(p.size(), 0.0);
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const double arc = std::max(ell[i], 0.5);
    const Eigen::Vector2d a = p[i] - p[index_at_arc(s, i, arc, false)];
    const Eigen::Vector2d b = p[index_at_arc(s, i, arc, true)] - p[i];
    if (a.norm() < 1e-9 || b.norm() < 1e-9) continue;
    out[i] = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
  }
  return out;
}

// The samples where the brush pivots: in each run of samples turning more than the threshold
// (and trailing more than a hair's breadth), the one that turns most.
std::vector<bool> pivots(const std::vector<double>& turn, const std::vector<double>& ell,
                         double threshold_rad) {
  std::vector<bool> out(turn.size(), false);
  for (std::size_t i = 0; i < turn.size();) {
    if (turn[i] <= threshold_rad || ell[i] < 0.05) {
      ++i;
      continue;
    }
    std::size_t best = i;
    for (; i < turn.size() && turn[i] > threshold_rad; ++i)
      if (turn[i] > turn[best]) best = i;
    out[best] = true;
  }
  return out;
}

// The handle radius whose steady contact circle has radius `contact_radius` (the contact circle
// grows with the handle's: bisection).
double handle_radius_for(double contact_radius, double ell, double sigma) {
  const auto contact = [&](double r) {
    const Eigen::Vector2d l = steady_lag(ell, sigma, r);
    return std::hypot(l.x(), r - l.y());
  };
  double lo = 0.0, hi = contact_radius + ell + sigma + 1.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (contact(mid) < contact_radius ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Where the handle must be for the contact to be at `c`, heading `tau`, on a circle of signed
// curvature `kappa`, in the steady state.
Eigen::Vector2d lead_handle(const Eigen::Vector2d& c, const Eigen::Vector2d& tau, double kappa,
                            double ell, double sigma) {
  if (std::abs(kappa) < 1e-6 || sigma <= 1e-9) return c + ell * tau;
  const double rc = 1.0 / std::abs(kappa), rh = handle_radius_for(rc, ell, sigma);
  const Eigen::Vector2d l = steady_lag(ell, sigma, rh);  // (a, b) in the handle's frame
  const double along = l.x() * rh / rc;
  const double inward = (-l.x() * l.x() + l.y() * (rh - l.y())) / rc;
  const Eigen::Vector2d nu = (kappa > 0.0 ? 1.0 : -1.0) * left_normal(tau);
  return c - along * tau - inward * nu;
}

}  // namespace

CompensatedPath compensate_path(const std::vector<Eigen::Vector2d>& target,
                                const std::vector<double>& descent, const BrushLag& lag) {
  const std::size_t n = target.size();
  CompensatedPath out;
  if (lag.none() || n < 2) {
    out.handle = target;
    out.descent = descent;
    out.pivot.assign(n, false);
    if (n) out.pivot[0] = true;
    for (std::size_t i = 0; i < n; ++i) out.source.push_back(i);
    return out;
  }
  std::vector<double> s(n, 0.0), ell(n);
  for (std::size_t i = 1; i < n; ++i) s[i] = s[i - 1] + (target[i] - target[i - 1]).norm();
  for (std::size_t i = 0; i < n; ++i) ell[i] = lag.lag_at(descent[i]);
  const std::vector<bool> pivot =
      pivots(turning(target, s, ell), ell, lag.pivot_deg * std::numbers::pi / 180.0);
  std::size_t at = 0;
  const auto push = [&](const Eigen::Vector2d& h, double d, bool set_down) {
    out.handle.push_back(h);
    out.descent.push_back(d);
    out.pivot.push_back(set_down);
    out.source.push_back(at);
  };
  push(target[0], descent[0], true);
  for (std::size_t i = 1; i < n; ++i) {
    at = i;
    const double sigma = lag.relax_ratio * ell[i];
    if (pivot[i] && i + 1 < n) {
      // Led straight past the corner so that the contact reaches it, then set down on it.
      const Eigen::Vector2d in = (target[i] - target[i - 1]).normalized();
      push(target[i] + ell[i] * in, descent[i], false);
      push(target[i], descent[i], true);
      continue;
    }
    const std::size_t a = i - 1, b = std::min(i + 1, n - 1);
    const Eigen::Vector2d tau = (target[b] - target[a]).normalized();
    const double kappa = b == i ? 0.0 : curvature(target[a], target[i], target[b]);
    push(lead_handle(target[i], tau, kappa, ell[i], sigma), descent[i], false);
  }
  return out;
}

}  // namespace suiboku
