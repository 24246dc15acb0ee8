#include "core/robot/turning_points.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/robot/stroke_fit.hpp"

using namespace suiboku;

TEST(TurningPoints, TheCurveTurnsByThePapersAngles) {
  const auto v = turning_point_curve(14.0);
  ASSERT_EQ(v.size(), 8u);
  for (std::size_t i = 1; i < v.size(); ++i) EXPECT_NEAR((v[i] - v[i - 1]).norm(), 14.0, 1e-9);
  // Checked by the stroke fit's own contingence angles (signed turning, radians).
  const std::vector<double> turn = contingence_angles(v);
  ASSERT_EQ(turn.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(180.0 - std::abs(turn[k]) * 180.0 / M_PI, kTurningAnglesDeg[k], 1e-9);
    double heading = 0.0;
    for (std::size_t j = 0; j <= k; ++j) heading += turn[j];
    EXPECT_LT(std::abs(heading), 95.0 * M_PI / 180.0);  // across the sheet, never doubling back
  }
}

TEST(TurningPoints, AnglesOnTheCurveItselfAreThePapersAndARoundedCornerIsStraighter) {
  const auto v = turning_point_curve(14.0);
  std::vector<Eigen::Vector2d> dense;
  for (std::size_t i = 0; i + 1 < v.size(); ++i)
    for (int k = 0; k < 50; ++k) dense.push_back(v[i] + (v[i + 1] - v[i]) * (k / 50.0));
  dense.push_back(v.back());
  const std::vector<Eigen::Vector2d> turning(v.begin() + 1, v.end() - 1);
  const auto exact = measured_angles_deg(dense, turning, 5.0);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(exact[k], kTurningAnglesDeg[k], 1e-6);
  // The first corner cut by a chord 2 mm either side: the angle opens towards 180°.
  std::vector<Eigen::Vector2d> cut{v[0]};
  const Eigen::Vector2d in = (v[1] - v[0]).normalized(), out = (v[2] - v[1]).normalized();
  cut.push_back(v[1] - 2.0 * in);
  cut.push_back(v[1] + 2.0 * out);
  cut.push_back(v[2]);
  const double rounded = measured_angles_deg(cut, {v[1]}, 5.0)[0];
  EXPECT_GT(rounded, kTurningAnglesDeg[0] + 5.0);
  EXPECT_TRUE(std::isnan(measured_angles_deg(cut, {Eigen::Vector2d(100, 100)}, 5.0)[0]));
}
