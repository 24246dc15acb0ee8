#include "core/calibration/calibration_sheet.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/base/error.hpp"

using namespace suiboku;

TEST(CalibrationSheet, LaysOutTableIsStrokesMarksAndCurveOnThePaper) {
  const Calibration c;
  SheetOptions paper;
  paper.descents_mm = paper_table_descents();
  const CalibrationSheet s = layout_calibration_sheet(c, paper);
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

// By default the sheet measures from near the touch to the deepest descent, finely near the tip:
// ten strokes, each descent about 1.49 times the one before, the widest still apart.
TEST(CalibrationSheet, TheDefaultDescentsRunFromNearTheTouchToTheDeepest) {
  Calibration c;
  const CalibrationSheet s = layout_calibration_sheet(c);
  ASSERT_EQ(s.strokes.size(), 10u);
  EXPECT_DOUBLE_EQ(s.strokes.front().descent_mm, 0.5);
  EXPECT_DOUBLE_EQ(s.strokes.back().descent_mm, c.max_descent_mm);
  int below_2mm = 0;
  for (std::size_t i = 1; i < s.strokes.size(); ++i) {
    const double ratio = s.strokes[i].descent_mm / s.strokes[i - 1].descent_mm;
    EXPECT_NEAR(ratio, std::pow(36.0, 1.0 / 9.0), 0.06) << i;
    below_2mm += s.strokes[i - 1].descent_mm < 2.0;
  }
  EXPECT_EQ(below_2mm, 4);  // four strokes where the paper's sheet has none
  for (std::size_t i = 0; i < s.strokes.size(); ++i)
    for (std::size_t j = i + 1; j < s.strokes.size(); ++j)
      EXPECT_GE((s.strokes[i].from_mm - s.strokes[j].from_mm).norm(), 19.9);
  // A shallower arm limit: the same progression up to it.
  c.max_descent_mm = 8.0;
  const std::vector<double> d = fine_descents(c);
  ASSERT_EQ(d.size(), 10u);
  EXPECT_DOUBLE_EQ(d.front(), 0.5);
  EXPECT_DOUBLE_EQ(d.back(), 8.0);
  EXPECT_TRUE(std::is_sorted(d.begin(), d.end()));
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
      error(swap("\"descent_mm\": 0.75", "\"descent_mm\": \"0.75\"")).find("strokes[1].descent_mm"),
      std::string::npos);
  const std::string north = error(swap("\"top-right\"", "\"north\""));
  EXPECT_NE(north.find("marks[1].name"), std::string::npos) << north;
  EXPECT_NE(north.find("(the top-right mark)"), std::string::npos) << north;
  EXPECT_NE(error(swap("\"safe_height_mm\"", "\"safe\"")).find("sheet.json: calibration"),
            std::string::npos);
  EXPECT_THROW(layout_calibration_sheet(Calibration{}, SheetOptions{{2.0, 30.0}}), Error);
}

TEST(CalibrationSheet, TheLagSheetHasFourDirectionsAtThreeDescentsAndIsPaintedAsCommanded) {
  Calibration c;
  c.lag = {1.0, 0.2, 1.0, 35.0};  // a calibrated lag the sheet must not compensate
  SheetOptions o;
  o.lag = true;
  const CalibrationSheet s = layout_calibration_sheet(c, o);
  EXPECT_TRUE(s.strokes.empty());
  ASSERT_EQ(s.lag_strokes.size(), 12u);
  const Eigen::Vector2d dirs[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (std::size_t i = 0; i < 12; ++i) {
    const SheetStroke& st = s.lag_strokes[i];
    EXPECT_DOUBLE_EQ(st.descent_mm, (i < 4 ? 4.0 : i < 8 ? 10.0 : 16.0)) << i;
    EXPECT_NEAR((st.to_mm - st.from_mm).norm(), 20.0, 1e-9);
    EXPECT_NEAR(((st.to_mm - st.from_mm).normalized() - dirs[i % 4]).norm(), 0.0, 1e-12);
    // On the paper, its lifted end (and the half of a 14 mm footprint round it) too.
    const Eigen::Vector2d far = st.to_mm + 7.0 * dirs[i % 4];
    EXPECT_GE(far.minCoeff(), 0.0) << i;
    EXPECT_LE(far.x(), s.width_mm) << i;
    EXPECT_LE(far.y(), s.height_mm) << i;
  }
  // The lifted ends stay 3 mm or more clear of every other stroke's line, the marks and the curve,
  // for the footprints of a Table I brush (4, 10.5 and 14 mm wide).
  const double half[3] = {2.0, 5.25, 7.0};
  const auto segment_distance = [](const Eigen::Vector2d& p, const SheetStroke& q) {
    const Eigen::Vector2d d = q.to_mm - q.from_mm;
    const double t = std::clamp((p - q.from_mm).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (p - (q.from_mm + t * d)).norm();
  };
  for (std::size_t i = 0; i < 12; ++i) {
    const Eigen::Vector2d end = s.lag_strokes[i].to_mm;
    for (std::size_t j = 0; j < 12; ++j) {
      if (j == i) continue;
      EXPECT_GE(segment_distance(end, s.lag_strokes[j]) - half[i / 4] - half[j / 4], 3.0)
          << i << " and " << j;
    }
    for (const SheetMark& m : s.marks) EXPECT_GE((end - m.centre_mm).norm() - half[i / 4], 6.0);
    for (const Eigen::Vector2d& p : s.curve_mm) EXPECT_GE((end - p).norm() - half[i / 4], 3.0);
  }
  // Its program: each lag stroke drawn on the commanded line, from its start to its end.
  const RobotProgram p = calibration_sheet_program(s);
  EXPECT_EQ(p.summary.strokes, 4 + 12 + 1);
  std::map<std::uint64_t, std::vector<Eigen::Vector3d>> drawn;
  for (const Motion& m : p.motions)
    if (m.stroke_id != 0 && (m.kind == MotionKind::Lower || m.kind == MotionKind::Draw))
      drawn[m.stroke_id].push_back(m.target);
  std::size_t checked = 0;
  for (const auto& [id, targets] : drawn) {
    for (const SheetStroke& st : s.lag_strokes) {
      const Eigen::Vector2d a = sheet_to_robot(st.from_mm, c), b = sheet_to_robot(st.to_mm, c);
      if ((targets.front().head<2>() - a).norm() > 1e-9) continue;
      EXPECT_LT((targets.back().head<2>() - b).norm(), 1e-9) << id;
      for (const Eigen::Vector3d& t : targets) {
        const Eigen::Vector2d ab = b - a, at = t.head<2>() - a;
        EXPECT_LT(std::abs(ab.x() * at.y() - ab.y() * at.x()) / ab.norm(), 1e-9) << id;
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12u);
  // Its description round-trips; an old one (no lag_strokes) still parses; bad ones name the field.
  const CalibrationSheet t = parse_sheet(sheet_to_json(s), "lag.json");
  ASSERT_EQ(t.lag_strokes.size(), 12u);
  EXPECT_TRUE(t.strokes.empty());
  EXPECT_NEAR((t.lag_strokes[7].to_mm - s.lag_strokes[7].to_mm).norm(), 0.0, 1e-12);
  EXPECT_TRUE(
      parse_sheet(sheet_to_json(layout_calibration_sheet(c)), "w.json").lag_strokes.empty());
  std::string text = sheet_to_json(s);
  const std::string key = "\"lag_strokes\": [";
  text.replace(text.find(key), key.size(), "\"lag_strokes\": [{\"descent_mm\": 4}, ");
  try {
    parse_sheet(text, "lag.json");
    ADD_FAILURE() << "a lag stroke without from_mm parsed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("lag_strokes[0].from_mm"), std::string::npos) << e.what();
  }
  o.lag_descents_mm = {4.0, 4.0, 16.0};
  EXPECT_THROW(layout_calibration_sheet(c, o), Error);
}
