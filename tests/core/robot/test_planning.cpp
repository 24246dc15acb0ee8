#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/base/error.hpp"
#include "core/robot/stroke_order.hpp"
#include "core/robot/trapezoid.hpp"

using namespace suiboku;

TEST(Trapezoid, TimesMatchTheClosedFormAndAStepIntegration) {
  for (const auto& [d, v, a] : std::vector<std::tuple<double, double, double>>{
           {100.0, 80.0, 400.0}, {5.0, 80.0, 400.0}, {16.0, 80.0, 400.0}, {300.0, 120.0, 200.0}}) {
    const TrapezoidProfile p = trapezoid(d, v, a);
    const double closed = d >= v * v / a ? d / v + v / a : 2.0 * std::sqrt(d / a);
    EXPECT_NEAR(p.duration(), closed, 1e-12);
    // By another route: integrate the speed law step by step until the distance is covered.
    double x = 0.0, speed = 0.0, t = 0.0;
    const double dt = 1e-5;
    while (x < d) {
      const double brake = speed * speed / (2.0 * a);  // distance needed to stop
      if (d - x <= brake)
        speed = std::max(speed - a * dt, 1e-9);
      else
        speed = std::min(speed + a * dt, v);
      x += speed * dt;
      t += dt;
    }
    EXPECT_NEAR(t, closed, 0.01 * closed) << d << " " << v << " " << a;
    // Position: starts and ends right, never exceeds the cruise speed.
    EXPECT_DOUBLE_EQ(p.position(0.0), 0.0);
    EXPECT_NEAR(p.position(p.duration()), d, 1e-9);
    for (double s = 0.0; s + 1e-3 < p.duration(); s += 1e-3)
      EXPECT_LE(p.position(s + 1e-3) - p.position(s), v * 1e-3 + 1e-9);
  }
  EXPECT_DOUBLE_EQ(trapezoid(0.0, 80.0, 400.0).duration(), 0.0);
  EXPECT_THROW(trapezoid(10.0, 0.0, 400.0), Error);
  EXPECT_THROW(trapezoid(-1.0, 80.0, 400.0), Error);
}

TEST(StrokeOrder, TravelOrderCutsPenUpTravelByFortyPercentOnRandomSets) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(0.0, 200.0), ang(0.0, 6.283185), len(5.0, 40.0);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<StrokeEnds> strokes;
    for (int i = 0; i < 60; ++i) {
      const Eigen::Vector2d a(pos(rng), pos(rng));
      const double t = ang(rng), l = len(rng);
      strokes.push_back({a, a + l * Eigen::Vector2d(std::cos(t), std::sin(t))});
    }
    const Eigen::Vector2d home(100.0, -20.0);
    const double artist = travel_length(strokes, artist_order(strokes.size()), home);
    for (const bool keep : {false, true}) {
      const auto order = travel_order(strokes, home, keep);
      // A permutation, every stroke once; kept directions are kept.
      std::vector<int> seen(strokes.size(), 0);
      for (const auto& o : order) {
        ++seen[o.index];
        if (keep) {
          EXPECT_FALSE(o.reversed);
        }
      }
      for (const int c : seen) EXPECT_EQ(c, 1);
      const double travel = travel_length(strokes, order, home);
      EXPECT_LT(travel, 0.6 * artist) << "trial " << trial << " keep " << keep;
    }
  }
}
