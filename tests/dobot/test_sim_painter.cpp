#include "dobot/sim_painter.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/robot/robot_paper.hpp"

using namespace suiboku;
using namespace suiboku::dobot;

TEST(SimPainter, WidthFollowsTheDescentInkFollowsTheDips) {
  const Calibration c;
  const DescentFit fit = fit_descent(c.descent_table);
  const double paper_z = c.paper_probes[0].z();
  SimPainter painter(c);
  const Eigen::Vector3d above_stone(c.thick.centre.x(), c.thick.centre.y(), 10.0);
  const double lambda = 5.0 / 12.0, t_dip = 2.0;
  const Eigen::Vector3d in_ink(c.thick.centre.x(), c.thick.centre.y(),
                               c.thick.surface_z_mm - lambda * c.brush_length_mm);
  painter.move(above_stone, in_ink, 0.0, 0.0);
  painter.move(in_ink, in_ink, 0.0, t_dip);
  // Out over the rim: a scrape.
  const Eigen::Vector3d rim(c.thick.centre.x(), c.thick.centre.y() - 0.9 * c.thick.radius_mm,
                            c.thick.surface_z_mm + 1.0);
  painter.move(in_ink, rim, t_dip, t_dip + 0.2);
  EXPECT_EQ(painter.scrapes(), 1);
  const InkOptions o;
  EXPECT_NEAR(painter.brush().held, 0.85 * lambda * (1.0 - std::exp(-o.c3 * t_dip)), 0.01);
  EXPECT_TRUE(painter.strokes().empty());  // nothing touched the paper yet
  // A 40 mm line along robot x at a descent of 4 mm, then lifted.
  const double d = 4.0;
  const Eigen::Vector3d a(200.0, 0.0, paper_z + 5.0), b(200.0, 0.0, paper_z - d),
      e(240.0, 0.0, paper_z - d), up(240.0, 0.0, paper_z + 5.0);
  painter.move(a, b, 10.0, 10.1);
  painter.move(b, e, 10.1, 10.6);
  painter.move(e, up, 10.6, 10.7);
  const auto strokes = painter.strokes();
  ASSERT_EQ(strokes.size(), 1u);
  const BrushStroke& s = strokes[0];
  // On the sheet: robot (x, y) → paper (y − y_min, x − x_min).
  EXPECT_LT((s.centre_mm.front() - robot_to_paper_mm({200.0, 0.0}, c)).norm(), 1e-4);
  EXPECT_LT((s.centre_mm.back() - robot_to_paper_mm({240.0, 0.0}, c)).norm(), 1e-4);
  const float width = static_cast<float>((d - fit.b) / fit.w);  // Table I's fit, inverted
  EXPECT_NEAR(s.width_mm[s.width_mm.size() / 2], width, 1e-4);
  EXPECT_NEAR(s.width_mm.front(), width, 1e-4);  // pressed down on the spot: its full width
  // Ink is spent along the line: dryness grows, the tone lightens.
  EXPECT_GT(s.dryness.back(), s.dryness.front());
  EXPECT_LE(s.tone.back(), s.tone.front());
}

TEST(SimPainter, PaintsWithTheBrushsOwnTruthNotTheCalibration) {
  const Calibration c;  // what the planner believes: Table I, paper at z = −20
  BrushTruth truth = truth_from_calibration(c);
  truth.width_table = {{0.0, 1.0}, {4.0, 3.0}, {8.0, 5.0}};  // saturates at 5 mm
  truth.tip_mm = 3.0;                                        // the tip touches 3 mm higher
  SimPainter painter(c, truth);
  const double paper_z = c.paper_probes[0].z();
  // 2 mm below the calibrated paper is 5 mm below where this tip touches: width 3.5 mm.
  const Eigen::Vector3d a(200.0, 0.0, paper_z - 2.0), b(240.0, 0.0, paper_z - 2.0);
  painter.move(a + Eigen::Vector3d(0, 0, 10), a, 0.0, 0.1);
  painter.move(a, b, 0.1, 0.6);
  painter.move(b, b + Eigen::Vector3d(0, 0, 10), 0.6, 0.7);
  // Deeper than the table: saturated.
  const Eigen::Vector3d d(200.0, 20.0, paper_z - 20.0), e(240.0, 20.0, paper_z - 20.0);
  painter.move(d + Eigen::Vector3d(0, 0, 30), d, 1.0, 1.1);
  painter.move(d, e, 1.1, 1.6);
  painter.move(e, e + Eigen::Vector3d(0, 0, 30), 1.6, 1.7);
  // 1 mm above the calibrated paper still touches this brush's tip (2 mm descent: 2 mm wide).
  const Eigen::Vector3d f(200.0, -20.0, paper_z + 1.0), g(240.0, -20.0, paper_z + 1.0);
  painter.move(f + Eigen::Vector3d(0, 0, 10), f, 2.0, 2.1);
  painter.move(f, g, 2.1, 2.6);
  painter.move(g, g + Eigen::Vector3d(0, 0, 10), 2.6, 2.7);
  const auto strokes = painter.strokes();
  ASSERT_EQ(strokes.size(), 3u);
  EXPECT_NEAR(strokes[0].width_mm[strokes[0].width_mm.size() / 2], 3.5, 1e-4);
  EXPECT_NEAR(strokes[1].width_mm[strokes[1].width_mm.size() / 2], 5.0, 1e-4);
  EXPECT_NEAR(strokes[2].width_mm[strokes[2].width_mm.size() / 2], 2.0, 1e-4);
}
