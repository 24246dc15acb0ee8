#include "core/robot/trapezoid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <vector>

#include "core/base/error.hpp"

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

TEST(Trapezoid, PeakSpeedIsTheCruiseOrTheTrianglesApex) {
  EXPECT_DOUBLE_EQ(trapezoid(100.0, 80.0, 400.0).peak_speed(), 80.0);  // 100 ≥ 80²/400 = 16
  EXPECT_NEAR(trapezoid(4.0, 80.0, 400.0).peak_speed(), std::sqrt(400.0 * 4.0), 1e-12);
}
