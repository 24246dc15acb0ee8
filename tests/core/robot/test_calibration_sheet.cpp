#include "core/robot/calibration_sheet.hpp"

#include <gtest/gtest.h>

#include "core/base/error.hpp"

using namespace suiboku;

TEST(CalibrationSheet, LaysOutTableIsStrokesMarksAndCurveOnThePaper) {
  const Calibration c;
  const CalibrationSheet s = layout_calibration_sheet(c);
  EXPECT_DOUBLE_EQ(s.width_mm, 120.0);
  EXPECT_DOUBLE_EQ(s.height_mm, 100.0);
  ASSERT_EQ(s.strokes.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(s.strokes[i].descent_mm, 2.0 + 2.0 * i);
  // The widest strokes (Table I: up to 16 mm at 18 mm) keep apart; every mark is a corner.
  for (std::size_t i = 0; i < 9; ++i)
    for (std::size_t j = i + 1; j < 9; ++j)
      EXPECT_GE((s.strokes[i].from_mm - s.strokes[j].from_mm).norm(), 19.9);
  ASSERT_EQ(s.marks.size(), 4u);
  EXPECT_EQ(s.marks[2].name, "bottom-right");
  EXPECT_NEAR(s.marks[2].centre_mm.x(), 114.0, 1e-9);
  // Six turning points on the curve (local extremes of v).
  int turns = 0;
  for (std::size_t i = 1; i + 1 < s.curve_mm.size(); ++i) {
    const double a = s.curve_mm[i].y() - s.curve_mm[i - 1].y(),
                 b = s.curve_mm[i + 1].y() - s.curve_mm[i].y();
    turns += a * b < 0 ? 1 : 0;
  }
  EXPECT_EQ(turns, 6);
  // Its program touches the paper at each descent below the calibrated plane.
  const RobotProgram p = calibration_sheet_program(s);
  const double paper_z = c.paper_probes[0].z();
  int deepest = 0;
  for (const Motion& m : p.motions)
    if (m.kind == MotionKind::Draw && std::abs(m.target.z() - (paper_z - 18.0)) < 1e-9) ++deepest;
  EXPECT_GT(deepest, 5);
  EXPECT_EQ(p.summary.strokes, 4 + 9 + 1);
  EXPECT_EQ(p.summary.dips, 14);  // thick ink before each
}

TEST(CalibrationSheet, DescriptionRoundTripsAndBadOnesNameTheField) {
  const CalibrationSheet s = layout_calibration_sheet(Calibration{});
  const CalibrationSheet t = parse_sheet(sheet_to_json(s), "sheet.json");
  ASSERT_EQ(t.strokes.size(), s.strokes.size());
  EXPECT_NEAR((t.strokes[4].to_mm - s.strokes[4].to_mm).norm(), 0.0, 1e-12);
  EXPECT_EQ(t.curve_mm.size(), s.curve_mm.size());
  EXPECT_EQ(t.marks[3].name, "bottom-left");
  const auto error = [](const std::string& text) {
    try {
      parse_sheet(text, "sheet.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string text = sheet_to_json(s);
  const auto swap = [&](const std::string& from, const std::string& to) {
    std::string x = text;
    x.replace(x.find(from), from.size(), to);
    return x;
  };
  EXPECT_NE(
      error(swap("\"descent_mm\": 4.0", "\"descent_mm\": \"4\"")).find("strokes[1].descent_mm"),
      std::string::npos);
  const std::string north = error(swap("\"top-right\"", "\"north\""));
  EXPECT_NE(north.find("marks[1].name"), std::string::npos) << north;
  EXPECT_NE(north.find("(the top-right mark)"), std::string::npos) << north;
  EXPECT_NE(error(swap("\"safe_height_mm\"", "\"safe\"")).find("sheet.json: calibration"),
            std::string::npos);
  EXPECT_THROW(layout_calibration_sheet(Calibration{}, SheetOptions{{2.0, 30.0}}), Error);
}
