#include "core/planning/robot_program.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/base/error.hpp"
#include "tests/support/strokes.hpp"

using namespace suiboku;

using test::wavy_strokes;

TEST(RobotProgram, NoutanHasExactlyTheStructureOfEquation4) {
  const Calibration c;
  const StrokeStyle style{InkStyle::NoutanGradient, 5.0f / 12, 2.0f};
  const std::vector<Motion> m = noutan_actions(c, style);
  // Four times: A_tran above P_light, A_dip into it, dwell T_dip, A_tran to the rim point, two
  // A_scrape moves; then A_tran above P_thick, A_dip, dwell.
  ASSERT_EQ(m.size(), 4u * 6u + 3u);
  const double depth = c.light.surface_z_mm - style.dipped_ratio * c.brush_length_mm;
  const double r = c.light.radius_mm, k = std::numbers::pi / 4.0;
  for (int n = 1; n <= 4; ++n) {
    const std::size_t b = static_cast<std::size_t>(6 * (n - 1));
    EXPECT_EQ(m[b].kind, MotionKind::Travel);
    EXPECT_EQ(m[b].action, MotionAction::Travel);
    EXPECT_LT((m[b].target.head<2>() - c.light.centre).norm(), 1e-9);
    EXPECT_EQ(m[b + 1].kind, MotionKind::Dip);
    EXPECT_NEAR(m[b + 1].target.z(), depth, 1e-9);
    EXPECT_EQ(m[b + 2].kind, MotionKind::Dwell);
    EXPECT_NEAR(m[b + 2].duration_s, 2.0, 1e-9);
    // P_light + ((−1)^n r cos π/4, (−1)^⌊n/2⌋ r sin π/4), written out here by hand.
    const Eigen::Vector2d rim =
        c.light.centre + Eigen::Vector2d(std::pow(-1.0, n) * r * std::cos(k),
                                         std::pow(-1.0, n / 2) * r * std::sin(k));
    EXPECT_EQ(m[b + 3].action, MotionAction::Travel);
    EXPECT_LT((m[b + 3].target.head<2>() - rim).norm(), 1e-9) << "n = " << n;
    EXPECT_EQ(m[b + 4].kind, MotionKind::Scrape);
    EXPECT_EQ(m[b + 5].kind, MotionKind::Scrape);
    EXPECT_GT(m[b + 5].target.z(), m[b + 4].target.z());  // scraping rises off the rim
  }
  EXPECT_LT((m[24].target.head<2>() - c.thick.centre).norm(), 1e-9);
  EXPECT_EQ(m[25].kind, MotionKind::Dip);
  EXPECT_NEAR(m[25].target.z(), c.thick.surface_z_mm - style.dipped_ratio * c.brush_length_mm,
              1e-9);
  EXPECT_EQ(m[26].kind, MotionKind::Dwell);
}

TEST(RobotProgram, PlansEveryStyleSafelyAndSummarises) {
  const Calibration c;
  for (const InkStyle ink :
       {InkStyle::NoutanGradient, InkStyle::NoutanThick, InkStyle::NoutanLight, InkStyle::Kasure}) {
    const RobotProgram p = plan_program(wavy_strokes(ink), c);
    EXPECT_EQ(p.summary.strokes, 6);
    EXPECT_GE(p.summary.dips, 1);
    if (ink == InkStyle::Kasure) {
      EXPECT_EQ(p.summary.dips, 6);  // one dry dip per stroke
    }
    // The naive plan (artist order, a dip before every stroke) takes longer.
    ProgramOptions naive;
    naive.artist_order = true;
    naive.dip_every_stroke = true;
    const RobotProgram q = plan_program(wavy_strokes(ink), c, naive);
    EXPECT_EQ(q.summary.dips, 6);
    EXPECT_LE(p.summary.time_s, q.summary.time_s + 1e-9) << ink_style_name(ink);
    EXPECT_GT(p.summary.drawn_mm, 100.0);
    EXPECT_LE(p.summary.travel_ordered_mm, p.summary.travel_artist_mm + 1e-9);
    double time = 0.0;
    for (const Motion& m : p.motions) {
      time += m.duration_s;
      check_motion(m, c, "re-check");  // every target is safe (throws otherwise)
      if (m.kind == MotionKind::Draw) {
        EXPECT_TRUE(c.paper.contains(m.target.head<2>()));
        EXPECT_GE(m.target.z(), -20.0 - c.max_descent_mm - 1e-9);
        EXPECT_LE(m.target.z(), -20.0 + 1e-9);
      }
    }
    EXPECT_NEAR(p.summary.time_s, time, 1e-9);
    // The painting fills the paper inside its margin.
    double xmax = -1e9, xmin = 1e9;
    for (const Motion& m : p.motions)
      if (m.kind == MotionKind::Draw)
        xmax = std::max(xmax, m.target.x()), xmin = std::min(xmin, m.target.x());
    EXPECT_NEAR(std::max(xmax - 230.0, 230.0 - xmin), 50.0 - c.margin_mm, 1.0);
  }
}

TEST(RobotProgram, UnsafeTargetsAreRefusedWholeWithTheStrokeNamed) {
  const Calibration c;
  Motion draw;
  draw.kind = MotionKind::Draw;
  draw.target = {230.0, 0.0, -25.0};
  EXPECT_NO_THROW(check_motion(draw, c, "ok"));
  draw.target = {300.0, 0.0, -25.0};  // off the paper
  EXPECT_THROW(check_motion(draw, c, "x"), Error);
  draw.target = {230.0, 0.0, -20.0 - c.max_descent_mm - 1.0};  // too low
  EXPECT_THROW(check_motion(draw, c, "x"), Error);
  Motion far;
  far.kind = MotionKind::Travel;
  far.target = {400.0, 0.0, 30.0};  // unreachable
  try {
    check_motion(far, c, "motion 7 (travel, stroke 3)");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("stroke 3"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("unreachable"), std::string::npos);
  }
  // A long stroke with a small reservoir re-dips inside it and resumes with an overlap.
  ProgramOptions small;
  small.capacity_share = 0.05;
  const RobotProgram r = plan_program(wavy_strokes(InkStyle::NoutanThick), c, small);
  EXPECT_GT(r.summary.dips, 6);
  // A paper the arm cannot reach: the whole program is refused, naming a stroke.
  Calibration bad = c;
  bad.paper = {320.0, 420.0, -60.0, 60.0};
  for (auto& p : bad.paper_probes) p.x() += 140.0;
  try {
    plan_program(wavy_strokes(InkStyle::NoutanThick), bad);
    FAIL() << "planned a program off the reachable workspace";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("stroke"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unreachable"), std::string::npos) << e.what();
  }
}

TEST(ImageToRobot, UnmapInvertsMap) {
  const RobotProgram p = plan_program(wavy_strokes(InkStyle::NoutanThick, 2), Calibration{});
  for (const Eigen::Vector2d& px :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(100, 80), Eigen::Vector2d(412.5, -3.25)})
    EXPECT_LT((p.image_map.unmap(p.image_map.map(px)) - px).norm(), 1e-9);
}

namespace {

// One picked zigzag of `points` points across a 256 × 256 image, in Kasure (never re-dipped inside
// the stroke, so the program draws its arc once, without resume overlaps).
Stroke zigzag_stroke(std::uint64_t id, int points) {
  Stroke s;
  s.id = id;
  s.picked = true;
  s.style.ink = InkStyle::Kasure;
  for (int i = 0; i < points; ++i)
    s.shape.points.emplace_back(i % 2 ? 250.0f : 6.0f,
                                6.0f + 244.0f * static_cast<float>(i) / (points - 1));
  return s;
}

}  // namespace

// The drawn length on the sheet is bounded per stroke and per program before any robot sample
// is made; a painting just under the program's bound would take many hours to draw.
TEST(RobotProgram, DrawnLengthIsBoundedPerStrokeAndPerProgram) {
  const Calibration c;
  ProgramOptions o;
  o.image_width_px = o.image_height_px = 256;
  StrokeSet one;
  one.strokes.push_back(zigzag_stroke(1, 40));
  const double mm = plan_program(one, c, o).summary.drawn_mm;
  ASSERT_GT(mm, 500.0);
  ASSERT_LT(mm, kMaxStrokeDrawnMm);

  StrokeSet many;
  const int copies = static_cast<int>(kMaxProgramDrawnMm / mm) + 2;
  for (int k = 1; k <= copies; ++k) many.strokes.push_back(zigzag_stroke(k, 40));
  try {
    plan_program(many, c, o);
    ADD_FAILURE() << copies << " strokes of " << mm << " mm were planned";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a program may draw at most 200000 mm"), std::string::npos)
        << e.what();
  }

  StrokeSet endless;
  endless.strokes.push_back(zigzag_stroke(7, 200));
  try {
    plan_program(endless, c, o);
    ADD_FAILURE() << "a 200-point zigzag was planned";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("stroke 7: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("a stroke may be at most 5000 mm"), std::string::npos);
  }
}
