#include "dobot/sim_painter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/ink/ink_painting.hpp"
#include "core/planning/robot_paper.hpp"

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

namespace {

// A straight line along robot x at `descent`, set down and lifted vertically.
std::vector<BrushStroke> paint_line(const Calibration& c, const BrushTruth& truth, double descent,
                                    double x0, double x1) {
  SimPainter painter(c, truth);
  const double paper_z = c.paper_probes[0].z();
  const Eigen::Vector3d a(x0, 0.0, paper_z - descent), b(x1, 0.0, paper_z - descent), up(0, 0, 10);
  painter.move(a + up, a, 0.0, 0.1);
  painter.move(a, b, 0.1, 0.6);
  painter.move(b, b + up, 0.6, 0.7);
  // The geometry is under test, not the ink (the brush was never dipped): a full tone.
  std::vector<BrushStroke> strokes = painter.strokes();
  for (BrushStroke& s : strokes) {
    std::fill(s.tone.begin(), s.tone.end(), 0.9f);
    s.dryness.clear();
  }
  return strokes;
}

// Along the rendered line's middle row (paper u = const), the first and last inked v in mm.
std::pair<double, double> ink_extent(const cv::Mat& img, float px_per_mm, double u_mm) {
  cv::Mat gray;
  cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
  const int col = static_cast<int>(u_mm * px_per_mm);
  int first = -1, last = -1;
  for (int y = 0; y < gray.rows; ++y)
    if (gray.at<std::uint8_t>(y, col) < 128) {
      if (first < 0) first = y;
      last = y;
    }
  return {(first + 0.5) / px_per_mm, (last + 0.5) / px_per_mm};
}

}  // namespace

TEST(SimPainter, WithoutALagThePaperIsTodays) {
  const Calibration c;
  const BrushTruth truth = truth_from_calibration(c);  // no "lag" in it
  const auto strokes = paint_line(c, truth, 6.0, 200.0, 240.0);
  ASSERT_EQ(strokes.size(), 1u);
  const BrushStroke& s = strokes[0];
  EXPECT_TRUE(s.tail_mm.empty());  // the renderer's own droplet cone
  // Every sample under the tool point: on the commanded line, from its start to its end.
  for (const Eigen::Vector2f& p : s.centre_mm) EXPECT_NEAR(p.x(), 60.0f, 1e-4f);  // y = 0 → u = 60
  EXPECT_NEAR(s.centre_mm.front().y(), 20.0f, 1e-4f);
  EXPECT_NEAR(s.centre_mm.back().y(), 60.0f, 1e-4f);
  // On its paper the ink runs from the start less the default cone (0.8 widths) to the end plus
  // a half width.
  PaintingOptions po;
  po.paper = robot_paper_layout(c);
  po.dpi = 254.0f;
  const cv::Mat img = render_painting(strokes, po);
  const double w = s.width_mm[s.width_mm.size() / 2];
  const auto [first, last] = ink_extent(img, po.dpi / 25.4f, 60.0);
  EXPECT_NEAR(first, 20.0 - 0.8 * w, 0.3);
  EXPECT_NEAR(last, 60.0 + 0.5 * w, 0.3);
}

TEST(SimPainter, ABentBrushLeavesADropletAndEndsItsLagShortOfTheHandle) {
  const Calibration c;
  BrushTruth truth = truth_from_calibration(c);
  truth.width_table = {{0.0, 1.0}, {10.0, 6.0}};
  truth.lag.table = {{0.0, 1.0}, {10.0, 3.0}};  // 2.2 mm at 6 mm
  truth.lag.relax_ratio = 1.0;
  truth.lag.droplet_tail = 1.0;
  const double descent = 6.0, lag = 2.2, w = 4.0;
  const auto strokes = paint_line(c, truth, descent, 200.0, 240.0);
  ASSERT_EQ(strokes.size(), 1u);
  const BrushStroke& s = strokes[0];
  ASSERT_EQ(s.tail_mm.size(), s.centre_mm.size());
  // Set down on the start; the contact settles ℓ behind the handle (40 mm is 18 relaxations).
  EXPECT_NEAR(s.centre_mm.front().y(), 20.0f, 1e-4f);
  EXPECT_NEAR(s.centre_mm.back().y(), 60.0 - lag, 1e-3);
  EXPECT_NEAR(s.width_mm.back(), w, 1e-4);
  // The tail trails behind the contact (−v here), a width long, from the set-down on.
  EXPECT_NEAR(s.tail_mm.front().y(), -w, 1e-4);
  EXPECT_NEAR(s.tail_mm.back().y(), -w, 1e-4);
  // On the paper: ink behind the set-down point along the tail (a teardrop, not the plain
  // 0.8-width cone), and the ink ends ℓ short of the handle's end (plus the half width).
  PaintingOptions po;
  po.paper = robot_paper_layout(c);
  po.dpi = 254.0f;
  const auto [first, last] = ink_extent(render_painting(strokes, po), po.dpi / 25.4f, 60.0);
  EXPECT_NEAR(first, 20.0 - w, 0.3);
  EXPECT_NEAR(last, 60.0 - lag + 0.5 * w, 0.3);
}

TEST(SimPainter, TheTrailSwingsRoundATurnAndResetsOffThePaper) {
  const Calibration c;
  BrushTruth truth = truth_from_calibration(c);
  truth.lag.table = {{0.0, 2.0}};
  SimPainter painter(c, truth);
  const double z = c.paper_probes[0].z() - 4.0;
  const Eigen::Vector3d a(200.0, 0.0, z), b(230.0, 0.0, z), e(230.0, 30.0, z), up(0, 0, 10);
  painter.move(a + up, a, 0.0, 0.1);
  painter.move(a, b, 0.1, 0.6);
  painter.move(b, e, 0.6, 1.1);
  painter.move(e, e + up, 1.1, 1.2);
  painter.move(a + up, a, 2.0, 2.1);  // set down again: the hairs straight
  painter.move(a, a + Eigen::Vector3d(0.1, 0, 0), 2.1, 2.2);
  const auto strokes = painter.strokes();
  ASSERT_EQ(strokes.size(), 2u);
  const BrushStroke& s = strokes[0];
  // After the corner the contact has swung onto the new run, 2 mm behind its end: robot (230, 28)
  // is paper (88, 50). At the corner itself the contact cut inside it (short of robot x = 230).
  EXPECT_NEAR(s.centre_mm.back().x(), 88.0f, 1e-3f);
  EXPECT_NEAR(s.centre_mm.back().y(), 50.0f, 1e-3f);
  double nearest = 1e9;
  for (const Eigen::Vector2f& p : s.centre_mm)
    nearest = std::min(nearest, static_cast<double>((p - Eigen::Vector2f(60.0f, 50.0f)).norm()));
  EXPECT_GT(nearest, 0.5);
  // The second stroke starts under the handle again (L reset when the brush left the paper), and
  // 0.1 mm on the trail has grown to ℓ (1 − e^(−0.1/σ)), σ = ℓ = 2 mm.
  EXPECT_NEAR(strokes[1].centre_mm.front().y(), 20.0f, 1e-4f);
  EXPECT_NEAR(strokes[1].centre_mm.back().y(), 20.1 - 2.0 * (1.0 - std::exp(-0.05)), 1e-4);
}
