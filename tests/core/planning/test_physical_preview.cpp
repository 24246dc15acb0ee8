#include "core/planning/physical_preview.hpp"

#include <gtest/gtest.h>

#include "core/base/polyline2d.hpp"

#include <cmath>

#include "tests/support/strokes.hpp"

using namespace suiboku;

namespace {

// Each stroke's drawn points (Lower and Draw targets) of a program planned without a lag: the
// fitted curve on the sheet.
std::map<std::uint64_t, std::vector<Eigen::Vector2d>> planned_curves(const RobotProgram& p) {
  std::map<std::uint64_t, std::vector<Eigen::Vector2d>> out;
  for (const Motion& m : p.motions)
    if (m.kind == MotionKind::Draw || m.kind == MotionKind::Lower)
      out[m.stroke_id].push_back(m.target.head<2>());
  return out;
}

double mean_distance(const std::vector<ContactRun>& runs,
                     const std::map<std::uint64_t, std::vector<Eigen::Vector2d>>& curves) {
  double sum = 0.0;
  int n = 0;
  for (const ContactRun& r : runs)
    for (const Eigen::Vector2d& c : r.contact) {
      sum += distance_to_path(c, curves.at(r.stroke_id));
      ++n;
    }
  return sum / n;
}

Calibration lagging(double lag_mm, double per_mm) {
  Calibration c;
  c.lag = {lag_mm, per_mm, 1.0};
  return c;
}

}  // namespace

TEST(PhysicalPreview, WithoutALagCompensationChangesNothingAndTheContactIsTheHandle) {
  const StrokeSet s = test::wavy_strokes(InkStyle::NoutanThick, 3);
  const Calibration c;
  ProgramOptions off;
  off.compensate_lag = false;
  const RobotProgram led = plan_program(s, c), plain = plan_program(s, c, off);
  ASSERT_EQ(led.motions.size(), plain.motions.size());
  for (std::size_t k = 0; k < led.motions.size(); ++k) {
    EXPECT_EQ(led.motions[k].target, plain.motions[k].target) << k;
    EXPECT_EQ(led.motions[k].kind, plain.motions[k].kind) << k;
  }
  for (const ContactRun& r : contact_runs(led.motions, c))
    for (std::size_t i = 0; i < r.contact.size(); ++i) EXPECT_EQ(r.contact[i], r.handle[i]);
}

TEST(PhysicalPreview, TheLedHandleKeepsTheContactOnThePlannedCurve) {
  const StrokeSet s = test::wavy_strokes(InkStyle::NoutanThick, 3);
  const Calibration lag = lagging(0.5, 0.3);
  ProgramOptions off;
  off.compensate_lag = false;
  const auto curves = planned_curves(plan_program(s, Calibration{}, off));
  const double led = mean_distance(contact_runs(plan_program(s, lag).motions, lag), curves);
  const double cut = mean_distance(contact_runs(plan_program(s, lag, off).motions, lag), curves);
  EXPECT_LT(led, 0.05);
  EXPECT_GT(cut, 4.0 * led);
}

TEST(PhysicalPreview, ALeadNeverLeavesTheCheckedPaper) {
  // Strokes across the whole image reach the sheet's margin; a lag longer than the margin would
  // lead the handle past the paper's edge.
  StrokeSet s = test::wavy_strokes(InkStyle::NoutanThick, 2);
  const Calibration c = lagging(9.0, 0.5);
  ASSERT_GT(c.lag.lag_at(2.0), c.margin_mm);
  const RobotProgram p = plan_program(s, c);  // checked: it would throw on an unsafe target
  int on_edge = 0;
  for (const Motion& m : p.motions) {
    if (m.kind != MotionKind::Draw && m.kind != MotionKind::Lower) continue;
    EXPECT_TRUE(c.paper.contains(m.target.head<2>())) << m.target.transpose();
    check_motion(m, c, "motion");
    const Eigen::Vector2d xy = m.target.head<2>();
    on_edge += xy.x() == c.paper.x_min || xy.x() == c.paper.x_max || xy.y() == c.paper.y_min ||
               xy.y() == c.paper.y_max;
  }
  EXPECT_GT(on_edge, 0);  // the lead was cut back at the edge
}

TEST(PhysicalPreview, ThePhysicalStrokesPaintTheContactAtTheCalibratedWidth) {
  const StrokeSet s = test::wavy_strokes(InkStyle::Kasure, 2);  // never re-dipped inside a stroke
  const Calibration c = lagging(0.5, 0.3);
  ProgramOptions off;
  off.compensate_lag = false;
  const RobotProgram p = plan_program(s, c, off);
  const std::vector<ContactRun> runs = contact_runs(p.motions, c);
  ASSERT_EQ(runs.size(), 2u);
  const std::vector<BrushStroke> strokes = physical_strokes(runs, c, {});
  ASSERT_EQ(strokes.size(), 2u);
  const WidthLaw law = width_law(c);
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_EQ(strokes[k].centre_mm.size(), runs[k].contact.size());
    const std::size_t mid = runs[k].contact.size() / 2;
    // The width round trips through the calibration's line: descent = w·t + b.
    EXPECT_NEAR(law.descent_for(strokes[k].width_mm[mid]), runs[k].descent_mm[mid], 1e-4);
    const double u = runs[k].contact[mid].y() - c.paper.y_min;
    EXPECT_NEAR(strokes[k].centre_mm[mid].x(), u, 1e-4);
    // The contact trails the handle by up to the line's lag at that descent (a little less on
    // the wave's bends: core/robot/brush_lag.hpp steady_lag).
    const double trail = (runs[k].contact[mid] - runs[k].handle[mid]).norm();
    EXPECT_LE(trail, c.lag.lag_at(runs[k].descent_mm[mid]) + 1e-9);
    EXPECT_GT(trail, 0.9 * c.lag.lag_at(runs[k].descent_mm[mid]));
  }
  EXPECT_NEAR(law.width_at(law.descent_for(6.5)), 6.5, 1e-9);
}

// A measured table that starts wider than the painting's thin tapers (the sheet's narrowest stroke
// 2.96 mm): the planner paints them at the table's first descent, not at a descent extrapolated
// below it, the physical preview draws them as wide as that descent paints, and the plan says so
// stroke by stroke.
TEST(PhysicalPreview, ThePlanAndThePreviewPaintOneWidthOutsideTheMeasuredTable) {
  Calibration c;
  c.monotone_table = {{2.0, 2.96}, {4.0, 5.0}, {8.0, 8.0}, {12.0, 9.0}};
  const WidthLaw law = width_law(c);
  ProgramOptions off;
  off.compensate_lag = false;
  const StrokeSet s = test::wavy_strokes(InkStyle::NoutanThick, 2);
  const RobotProgram p = plan_program(s, c, off);
  const PaperPlane plane = fit_paper_plane(c.paper_probes);
  for (const Motion& m : p.motions) {
    if (m.kind != MotionKind::Draw) continue;
    // Every drawn descent is one the table measured a width for.
    EXPECT_GE(plane.z(m.target.head<2>()) - m.target.z(), 2.0 - 1e-9);
  }
  const std::vector<ContactRun> runs = contact_runs(p.motions, c);
  const std::vector<BrushStroke> strokes = physical_strokes(runs, c, {});
  float narrowest = 1e9f;
  for (const BrushStroke& b : strokes)
    for (const float w : b.width_mm) narrowest = std::min(narrowest, w);
  EXPECT_NEAR(narrowest, 2.96, 1e-3);  // not the 2.18 mm an extrapolated line would preview
  // The ends of each stroke wanted less than the table measured: each stroke is warned about.
  ASSERT_EQ(p.width_warnings.size(), 2u);
  for (const WidthWarning& w : p.width_warnings) {
    EXPECT_LT(w.wanted_min_mm, 2.96);
    EXPECT_NEAR(w.painted_min_mm, 2.96, 1e-9);
    const std::string text = describe(w, law);
    EXPECT_NE(text.find("stroke " + std::to_string(w.stroke_id)), std::string::npos) << text;
    EXPECT_NE(text.find("narrower than the calibration measured (2.96 mm)"), std::string::npos)
        << text;
  }
}
