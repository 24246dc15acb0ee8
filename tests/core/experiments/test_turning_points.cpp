#include "core/experiments/turning_points.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/error.hpp"
#include "core/base/polyline2d.hpp"
#include "core/planning/stroke_fit.hpp"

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

// The curve drawn 3 px wide at the arm's painting scale (1024 px over 84 mm) and vectorized: the
// skeleton's pixels, checked against the ideal curve by geometry alone.
TEST(TurningPoints, ADrawnCurveComesBackAsOneUnevenlySampledLineOnItsInk) {
  const auto v = turning_point_curve(14.0);
  const double px_per_mm = 1024.0 / 84.0;
  const DrawnCurve d = extract_drawn_curve(v, px_per_mm, 3);
  EXPECT_EQ(d.px_per_mm, px_per_mm);
  const std::vector<Eigen::Vector2d> mm = d.mm();
  ASSERT_EQ(mm.size(), d.px.points.size());
  // One point per skeleton pixel along 98 mm: far more than the curve's 8 vertices, neighbours
  // 8-adjacent (1 or √2 px apart: unevenly sampled).
  double length_px = 0.0;
  for (std::size_t i = 1; i < v.size(); ++i) length_px += (v[i] - v[i - 1]).norm() * px_per_mm;
  EXPECT_GT(mm.size(), static_cast<std::size_t>(0.7 * length_px));
  bool diagonal = false, straight = false;
  for (std::size_t i = 1; i < d.px.points.size(); ++i) {
    const Eigen::Vector2f step = d.px.points[i] - d.px.points[i - 1];
    ASSERT_LE(step.cwiseAbs().maxCoeff(), 1.0f) << i;
    ASSERT_GT(step.norm(), 0.0f) << i;
    (step.x() != 0.0f && step.y() != 0.0f ? diagonal : straight) = true;
  }
  EXPECT_TRUE(diagonal && straight);
  // On the ink: every pixel within the line's half width of the curve, within a pixel away from
  // the turning points (thinning pulls a sharp corner's skeleton in), and it runs from the first
  // vertex to the last as the curve does.
  double sum = 0.0;
  for (const Eigen::Vector2d& p : mm) {
    const double off_px = distance_to_path(p, v) * px_per_mm;
    double to_vertex = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& q : v) to_vertex = std::min(to_vertex, (p - q).norm());
    EXPECT_LE(off_px, 1.5);
    if (to_vertex * px_per_mm > 3.0) {
      EXPECT_LE(off_px, 1.0);
    }
    sum += off_px;
  }
  EXPECT_LT(sum / static_cast<double>(mm.size()), 0.5);
  EXPECT_LT((mm.front() - v.front()).norm() * px_per_mm, 3.0);
  EXPECT_LT((mm.back() - v.back()).norm() * px_per_mm, 3.0);
  // It passes every turning point in order (the pieces the corner split cut are joined) and is
  // not the ideal polyline: its angles are near the paper's, not exactly them.
  const std::vector<Eigen::Vector2d> turning(v.begin() + 1, v.end() - 1);
  std::size_t last = 0;
  for (const Eigen::Vector2d& t : turning) {
    std::size_t nearest = 0;
    for (std::size_t i = 0; i < mm.size(); ++i)
      if ((mm[i] - t).norm() < (mm[nearest] - t).norm()) nearest = i;
    EXPECT_LT((mm[nearest] - t).norm() * px_per_mm, 3.0);  // within the line's width
    EXPECT_GT(nearest, last);
    last = nearest;
  }
  const std::vector<double> angles = measured_angles_deg(mm, turning, 5.0);
  double error = 0.0;
  for (std::size_t k = 0; k < 6; ++k) error += std::abs(angles[k] - kTurningAnglesDeg[k]) / 6.0;
  EXPECT_GT(error, 0.01);
  EXPECT_LT(error, 3.0);
}

TEST(TurningPoints, ADrawnCurveDrawnBackwardsRunsBackwardsAndBadInputIsRefused) {
  auto v = turning_point_curve(14.0);
  std::reverse(v.begin(), v.end());
  const std::vector<Eigen::Vector2d> mm = extract_drawn_curve(v, 10.0).mm();
  EXPECT_LT((mm.front() - v.front()).norm(), 0.3);
  EXPECT_THROW(extract_drawn_curve({v.front()}, 10.0), Error);
  EXPECT_THROW(extract_drawn_curve(v, 0.0), Error);
  // A line that crosses itself has a junction: four arms, not one line.
  const std::vector<Eigen::Vector2d> cross{{0, 0}, {10, 10}, {10, 0}, {0, 10}};
  EXPECT_THROW(extract_drawn_curve(cross, 10.0), Error);
}
