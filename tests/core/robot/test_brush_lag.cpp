#include "core/robot/brush_lag.hpp"

#include <gtest/gtest.h>

#include "core/base/polyline2d.hpp"

#include <cmath>
#include <numbers>

using namespace suiboku;

namespace {

std::vector<Eigen::Vector2d> line(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                  double step = 0.5) {
  std::vector<Eigen::Vector2d> out;
  const int n = static_cast<int>(std::ceil((b - a).norm() / step));
  for (int i = 0; i <= n; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / n));
  return out;
}

// What the arm does with a compensated path: at each pivot after the first sample it lifts the
// brush (one sample off the paper) and sets it down.
std::vector<Eigen::Vector2d> painted(const CompensatedPath& c, const BrushLag& lag) {
  std::vector<Eigen::Vector2d> h;
  std::vector<double> d;
  std::vector<bool> on;
  for (std::size_t i = 0; i < c.handle.size(); ++i) {
    if (i && c.pivot[i]) {
      h.push_back(c.handle[i]);
      d.push_back(-1.0);
      on.push_back(false);
    }
    h.push_back(c.handle[i]);
    d.push_back(c.descent[i]);
    on.push_back(true);
  }
  const std::vector<Eigen::Vector2d> contact = contact_path(h, d, lag);
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < contact.size(); ++i)
    if (on[i]) out.push_back(contact[i]);
  return out;
}

}  // namespace

// A table of measured lags is interpolated through, held at its ends, never below zero, and
// leads a straight run like the line of the same lag at that descent.
TEST(BrushLag, ATableOfMeasuredLagsIsInterpolatedAndHeldAtItsEnds) {
  BrushLag lag;
  lag.table = {{1.0, 0.5}, {5.0, 2.5}, {15.0, 3.0}};  // concave: fast near the touch, then flat
  EXPECT_DOUBLE_EQ(lag.lag_at(3.0), 1.5);
  EXPECT_DOUBLE_EQ(lag.lag_at(10.0), 2.75);
  EXPECT_DOUBLE_EQ(lag.lag_at(0.2), 0.5);
  EXPECT_DOUBLE_EQ(lag.lag_at(40.0), 3.0);
  EXPECT_DOUBLE_EQ(lag.lag_at(-1.0), 0.0);  // off the paper
  EXPECT_FALSE(lag.none());
  BrushLag line;
  line.lag_mm = lag.lag_at(8.0);
  std::vector<Eigen::Vector2d> handle;
  for (int i = 0; i <= 40; ++i) handle.emplace_back(i, 0.0);
  const std::vector<double> descent(handle.size(), 8.0);
  const auto a = contact_path(handle, descent, lag), b = contact_path(handle, descent, line);
  EXPECT_NEAR((a.back() - b.back()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(handle.back().x() - a.back().x(), lag.lag_at(8.0), 0.05);
  BrushLag zero;
  zero.table = {{1.0, 0.0}, {9.0, 0.0}};
  EXPECT_TRUE(zero.none());
}

TEST(BrushLag, AStraightRunEndsTheLagShortOfTheHandleAtItsDescent) {
  const BrushLag lag{0.4, 0.25, 1.0};
  for (const double depth : {2.0, 8.0}) {
    const auto h = line({0, 0}, {60, 0});
    const auto c = contact_path(h, std::vector<double>(h.size(), depth), lag);
    EXPECT_DOUBLE_EQ(c.front().x(), 0.0);  // set down under the handle
    EXPECT_NEAR(c.back().x(), 60.0 - (0.4 + 0.25 * depth), 1e-6);
    EXPECT_NEAR(c.back().y(), 0.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(lag.lag_at(-1.0), 0.0);
  EXPECT_DOUBLE_EQ((BrushLag{-3.0, 0.1}).lag_at(2.0), 0.0);
}

TEST(BrushLag, OnACircleTheContactRunsInsideAtTheSteadyLag) {
  // Integrated by small steps (an independent route: forward Euler of dL/ds), many laps.
  for (const double ratio : {1.0, 2.5}) {
    const double r = 12.0, ell = 3.0, sigma = ratio * ell;
    const BrushLag lag{ell, 0.0, ratio};
    std::vector<Eigen::Vector2d> h;
    for (int k = 0; k <= 8000; ++k) {
      const double a = 2.0 * std::numbers::pi * 4.0 * k / 8000.0;
      h.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    const auto c = contact_path(h, std::vector<double>(h.size(), 1.0), lag);
    Eigen::Vector2d l = Eigen::Vector2d::Zero();
    for (std::size_t i = 1; i < h.size(); ++i) {
      const Eigen::Vector2d d = h[i] - h[i - 1];
      const int sub = 50;
      for (int k = 0; k < sub; ++k) l += -(l + ell * d.normalized()) / sigma * (d.norm() / sub);
    }
    EXPECT_NEAR((c.back() - h.back() - l).norm(), 0.0, 5e-3) << ratio;
    const Eigen::Vector2d steady = steady_lag(ell, sigma, r);
    EXPECT_NEAR(c.back().norm(), std::hypot(steady.x(), r - steady.y()), 5e-3) << ratio;
    EXPECT_LT(c.back().norm(), r - 0.1);  // the corner is cut
  }
}

TEST(BrushLag, WithZeroLagCompensationChangesNothing) {
  const auto t = line({1, 2}, {30, 7});
  const std::vector<double> d(t.size(), 5.0);
  const CompensatedPath c = compensate_path(t, d, BrushLag{});
  ASSERT_EQ(c.handle.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(c.handle[i], t[i]);
  EXPECT_EQ(c.descent, d);
  EXPECT_EQ(std::count(c.pivot.begin(), c.pivot.end(), true), 1);
  const auto through = contact_path(t, d, BrushLag{});
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(through[i], t[i]);
}

TEST(BrushLag, TheCompensatedHandleMakesTheContactFollowACurve) {
  // An S of two arcs (radius 6 mm) then a straight run, at a descent that tapers.
  std::vector<Eigen::Vector2d> t;
  for (int k = 0; k <= 100; ++k) {
    const double a = std::numbers::pi * k / 100.0;
    t.emplace_back(6.0 - 6.0 * std::cos(a), 6.0 * std::sin(a));
  }
  for (int k = 1; k <= 100; ++k) {
    const double a = std::numbers::pi * k / 100.0;
    t.emplace_back(18.0 - 6.0 * std::cos(a), -6.0 * std::sin(a));
  }
  for (int k = 1; k <= 20; ++k) t.emplace_back(24.0, k * 1.0);
  std::vector<double> d;
  for (std::size_t i = 0; i < t.size(); ++i)
    d.push_back(3.0 + 4.0 * std::sin(std::numbers::pi * i / (t.size() - 1)));
  for (const double ratio : {1.0, 1.5}) {
    const BrushLag lag{0.5, 0.3, ratio};
    const CompensatedPath comp = compensate_path(t, d, lag);
    EXPECT_EQ(std::count(comp.pivot.begin(), comp.pivot.end(), true), 1);  // no sharp turn
    const auto with = painted(comp, lag);
    const auto without = contact_path(t, d, lag);
    double worst_with = 0.0, worst_without = 0.0;
    for (std::size_t i = 10; i < with.size(); ++i)
      worst_with = std::max(worst_with, distance_to_path(with[i], t));
    for (std::size_t i = 10; i < without.size(); ++i)
      worst_without = std::max(worst_without, distance_to_path(without[i], t));
    // Exact on arcs and straight runs; what is left is the hairs settling where the curvature
    // flips and after the brush is set down (quasi-steady: the more so the slower they swing).
    EXPECT_LT(worst_with, ratio == 1.0 ? 0.06 : 0.25) << ratio;
    EXPECT_LT(worst_with, worst_without / 3.0) << ratio;
    EXPECT_GT(worst_without, 0.4) << ratio;
    EXPECT_LT((with.back() - t.back()).norm(), 0.1) << ratio;  // the stroke ends where it should
  }
}

TEST(BrushLag, ASharpCornerIsPaintedWithAPivot) {
  auto t = line({0, 0}, {20, 0}, 1.0);
  const auto up = line({20, 0}, {20 + 20 * std::cos(2.2), 20 * std::sin(2.2)}, 1.0);
  t.insert(t.end(), up.begin() + 1, up.end());
  const std::vector<double> d(t.size(), 6.0);
  const BrushLag lag{0.5, 0.3, 1.0};
  const CompensatedPath comp = compensate_path(t, d, lag);
  ASSERT_EQ(std::count(comp.pivot.begin(), comp.pivot.end(), true), 2);
  const auto set_down = std::find(comp.pivot.begin() + 1, comp.pivot.end(), true);
  EXPECT_NEAR((comp.handle[set_down - comp.pivot.begin()] - Eigen::Vector2d(20, 0)).norm(), 0.0,
              1e-9);
  const auto with = painted(comp, lag);
  double worst = 0.0, nearest_corner = 1e9;
  for (const auto& p : with) {
    worst = std::max(worst, distance_to_path(p, t));
    nearest_corner = std::min(nearest_corner, (p - Eigen::Vector2d(20, 0)).norm());
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_LT(nearest_corner, 0.05);
  // Without the pivot the trailing contact cuts the corner by more than a millimetre.
  const auto cut = contact_path(t, d, lag);
  double closest = 1e9;
  for (const auto& p : cut) closest = std::min(closest, (p - Eigen::Vector2d(20, 0)).norm());
  EXPECT_GT(closest, 1.0);
}
