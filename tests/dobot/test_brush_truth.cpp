#include "dobot/brush_truth.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.hpp"

using namespace suiboku;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_brush_truth(text, "brush.json", Calibration{});
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BrushTruth, WithoutAFileItIsTheCalibration) {
  const Calibration c;
  const BrushTruth t = truth_from_calibration(c);
  const DescentFit fit = fit_descent(c.descent_table);
  for (double d : {0.0, 3.0, 17.0, 30.0})  // never saturates
    EXPECT_NEAR(t.width_at(d), std::max((d - fit.b) / fit.w, 0.0), 1e-12);
  EXPECT_EQ(t.width_at(-0.1), 0.0);
  EXPECT_NEAR(t.touch_plane().z({230.0, 10.0}), c.paper_probes[0].z(), 1e-9);
}

TEST(BrushTruth, ReadsATiltedPaperATallerTipAndASaturatingBrush) {
  const Calibration c;  // sheet centre (230, 0)
  const BrushTruth t = parse_brush_truth(
      R"({"suiboku_brush": 1, "width_table": [[2, 3], [4, 4], [6, 6], [10, 6]], "tip_mm": 3,
          "paper": {"z_mm": -21, "tilt_x_deg": 1}, "thick": {"centre": [250, 100],
          "radius_mm": 15, "surface_z_mm": -12}})",
      "brush.json", c);
  EXPECT_NEAR(t.width_at(3.0), 3.5, 1e-12);
  EXPECT_NEAR(t.width_at(1.0), 2.5, 1e-12);   // the first slope below the table
  EXPECT_NEAR(t.width_at(8.0), 6.0, 1e-12);   // saturated
  EXPECT_NEAR(t.width_at(40.0), 6.0, 1e-12);  // and beyond
  EXPECT_NEAR(t.paper.z({230.0, 0.0}), -21.0, 1e-9);
  EXPECT_NEAR(t.paper.z({330.0, 50.0}) - t.paper.z({230.0, 50.0}), 100.0 * std::tan(M_PI / 180),
              1e-9);
  EXPECT_NEAR(t.touch_plane().z({230.0, 0.0}), -18.0, 1e-9);
  EXPECT_NEAR(t.thick.surface_z_mm, -12.0, 1e-12);
  EXPECT_NEAR(t.light.surface_z_mm, c.light.surface_z_mm, 1e-12);  // not given: calibrated
  // And back.
  const BrushTruth again = parse_brush_truth(brush_truth_to_json(t, c), "again.json", c);
  EXPECT_NEAR(again.width_at(3.0), 3.5, 1e-12);
  EXPECT_NEAR(again.touch_plane().z({300.0, -40.0}), t.touch_plane().z({300.0, -40.0}), 1e-9);
}

TEST(BrushTruth, BadFilesNameTheFileAndTheField) {
  EXPECT_NE(error_of("{").find("brush.json"), std::string::npos);
  EXPECT_NE(error_of(R"({"width_table": [[0, 1], [2, 3]]})").find("brush.json: suiboku_brush"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"suiboku_brush": 1})").find("width_table: missing"), std::string::npos);
  EXPECT_NE(error_of(R"({"suiboku_brush": 1, "width_table": [[0, 1], [2, 3], [1, 4]]})")
                .find("width_table[2]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"suiboku_brush": 1, "width_table": [[0, 3], [2, 2]]})")
                .find("width_table[1]: descents must increase"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"suiboku_brush": 1, "width_table": [[0, 1], [2, 3]], "tip_mm": "x"})")
                .find("tip_mm: must be a number"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"suiboku_brush": 1, "width_table": [[0, 1], [2, 3]],
                         "paper": {"tilt_x_deg": 30}})")
                .find("paper.tilt_x_deg: must lie in"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"suiboku_brush": 1, "width_table": [[0, 1], [2, 3]],
                         "light": {"centre": [1], "radius_mm": 5, "surface_z_mm": 0}})")
                .find("light.centre"),
            std::string::npos);
}

TEST(BrushTruth, ReadsTheBendingBrushsLagTableAndWritesItBack) {
  const Calibration c;
  const BrushTruth none =
      parse_brush_truth(R"({"suiboku_brush": 1, "width_table": [[0, 1], [10, 9]]})", "b.json", c);
  EXPECT_TRUE(none.lag.none());
  EXPECT_EQ(none.lag.lag_at(10.0), 0.0);
  const BrushTruth t = parse_brush_truth(
      R"({"suiboku_brush": 1, "width_table": [[0, 1], [10, 9]],
          "lag": {"table": [[0, 0.5], [4, 1.5], [16, 3.0]], "relax_ratio": 2,
                  "droplet_tail": 0.5}})",
      "brush.json", c);
  ASSERT_FALSE(t.lag.none());
  EXPECT_NEAR(t.lag.lag_at(-1.0), 0.5, 1e-12);  // constant beyond the ends
  EXPECT_NEAR(t.lag.lag_at(2.0), 1.0, 1e-12);   // linear between entries: not the planner's line
  EXPECT_NEAR(t.lag.lag_at(10.0), 2.25, 1e-12);
  EXPECT_NEAR(t.lag.lag_at(30.0), 3.0, 1e-12);
  EXPECT_EQ(t.lag.relax_ratio, 2.0);
  EXPECT_EQ(t.lag.droplet_tail, 0.5);
  const BrushTruth again = parse_brush_truth(brush_truth_to_json(t, c), "again.json", c);
  EXPECT_NEAR(again.lag.lag_at(10.0), 2.25, 1e-12);
  EXPECT_EQ(again.lag.droplet_tail, 0.5);
  // Defaults: relax ratio 1, tail 0.8 widths.
  const BrushTruth d = parse_brush_truth(
      R"({"suiboku_brush": 1, "width_table": [[0, 1], [10, 9]], "lag": {"table": [[0, 2]]}})",
      "b.json", c);
  EXPECT_EQ(d.lag.relax_ratio, 1.0);
  EXPECT_NEAR(d.lag.droplet_tail, 0.8, 1e-12);
  EXPECT_NEAR(d.lag.lag_at(7.0), 2.0, 1e-12);
}

TEST(BrushTruth, BadLagFieldsNameTheField) {
  const std::string head = R"({"suiboku_brush": 1, "width_table": [[0, 1], [2, 3]], "lag": )";
  EXPECT_NE(error_of(head + "3}").find("brush.json: lag: must be an object"), std::string::npos)
      << error_of(head + "3}");
  EXPECT_NE(error_of(head + "{}}").find("lag.table: missing"), std::string::npos);
  EXPECT_NE(error_of(head + R"({"table": []}})").find("lag.table: needs at least one entry"),
            std::string::npos);
  EXPECT_NE(error_of(head + R"({"table": [[0, 1], [2]]}})").find("lag.table[1]: must be"),
            std::string::npos);
  EXPECT_NE(error_of(head + R"({"table": [[0, -1]]}})").find("lag.table[0]: the descent"),
            std::string::npos);
  EXPECT_NE(error_of(head + R"({"table": [[4, 1], [4, 2]]}})")
                .find("lag.table[1]: descents must increase"),
            std::string::npos);
  EXPECT_NE(error_of(head + R"({"table": [[0, 1]], "relax_ratio": 0}})")
                .find("lag.relax_ratio: must lie in"),
            std::string::npos);
  EXPECT_NE(error_of(head + R"({"table": [[0, 1]], "droplet_tail": "long"}})")
                .find("lag.droplet_tail: must be a number"),
            std::string::npos);
}
