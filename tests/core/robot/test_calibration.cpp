#include "core/robot/calibration.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/base/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;
using nlohmann::json;

TEST(Calibration, TheShippedFileIsTheDefaultsAndTheirFitIsThePapers) {
  const Calibration c = load_calibration(std::filesystem::path(SUIBOKU_MODELS_DIR) / ".." /
                                         "resources" / "calibration.json");
  EXPECT_EQ(calibration_to_json(c), calibration_to_json(Calibration{}));
  const DescentFit f = fit_descent(c.descent_table);
  EXPECT_NEAR(f.w, 1.178, 5e-4);
  EXPECT_NEAR(f.b, -0.801, 5e-4);
  EXPECT_NEAR(f.r2, 0.957, 5e-4);
  // The whole default paper is reachable from the travel plane down to the lowest brush height,
  // and so are the ink stones at their deepest dip.
  const PaperPlane plane = fit_paper_plane(c.paper_probes);
  for (double x = c.paper.x_min; x <= c.paper.x_max; x += 5.0)
    for (double y = c.paper.y_min; y <= c.paper.y_max; y += 5.0)
      for (const double dz : {-c.max_descent_mm, 0.0, c.safe_height_mm + 5.0}) {
        const IkResult ik = inverse_kinematics({x, y, plane.z({x, y}) + dz}, c.arm, c.limits);
        EXPECT_TRUE(ik.joints) << x << ", " << y << ", " << dz << ": " << ik.problem;
      }
  for (const InkStone& s : {c.light, c.thick})
    EXPECT_TRUE(inverse_kinematics(
                    {s.centre.x(), s.centre.y(), s.surface_z_mm - 7.0 / 12.0 * c.brush_length_mm},
                    c.arm, c.limits)
                    .joints);
}

TEST(Calibration, TheMonotoneTableIsOptionalAndSurvivesTheFile) {
  Calibration c;
  EXPECT_EQ(json::parse(calibration_to_json(c)).count("monotone_table"), 0u);
  EXPECT_TRUE(parse_calibration(calibration_to_json(c), "c.json").monotone_table.empty());
  c.monotone_table = {{2.0, 2.5}, {8.0, 6.0}, {14.0, 7.25}};
  const Calibration back = parse_calibration(calibration_to_json(c), "c.json");
  ASSERT_EQ(back.monotone_table.size(), 3u);
  EXPECT_EQ(back.monotone_table[2].descent_mm, 14.0);
  EXPECT_EQ(back.monotone_table[2].width_mm, 7.25);
  EXPECT_EQ(width_law(back).descent_for(6.0), 8.0);
}

TEST(Calibration, TheBrushLagIsOptionalAndSurvivesTheFile) {
  Calibration c;
  EXPECT_EQ(json::parse(calibration_to_json(c)).count("brush_lag"), 0u);
  EXPECT_TRUE(parse_calibration(calibration_to_json(c), "c.json").lag.none());
  c.lag = {0.4, 0.22, 1.3, 40.0};
  const Calibration back = parse_calibration(calibration_to_json(c), "c.json");
  EXPECT_EQ(back.lag.lag_mm, 0.4);
  EXPECT_EQ(back.lag.lag_per_mm, 0.22);
  EXPECT_EQ(back.lag.relax_ratio, 1.3);
  EXPECT_EQ(back.lag.pivot_deg, 40.0);
  json bad = json::parse(calibration_to_json(c));
  bad["brush_lag"]["relax_ratio"] = 0.0;
  try {
    parse_calibration(bad.dump(), "c.json");
    FAIL() << "a zero relaxation was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("c.json: brush_lag"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("relax_ratio"), std::string::npos) << e.what();
  }
  bad["brush_lag"] = 3;
  EXPECT_THROW(parse_calibration(bad.dump(), "c.json"), Error);
}

// A lag measured as a table replaces the line in the file and reads back as written; a table out
// of order or out of range is refused naming its entry.
TEST(Calibration, ABrushLagTableSurvivesTheFileAndBadOnesNameTheEntry) {
  Calibration c;
  c.lag.relax_ratio = 1.4;
  c.lag.table = {{0.5, 0.3}, {4.0, 1.4}, {10.0, 2.4}, {16.0, 2.9}, {22.0, 3.1}};  // concave
  const json j = json::parse(calibration_to_json(c));
  EXPECT_EQ(j["brush_lag"].count("lag_mm"), 0u);  // the table is the lag, not a line beside it
  const Calibration back = parse_calibration(j.dump(), "c.json");
  EXPECT_EQ(back.lag.table, c.lag.table);
  EXPECT_EQ(back.lag.relax_ratio, 1.4);
  EXPECT_EQ(calibration_to_json(back), calibration_to_json(c));
  const auto refusal = [&](json bad) {
    try {
      parse_calibration(bad.dump(), "c.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  json unordered = j;
  unordered["brush_lag"]["table"][2][0] = 3.0;
  EXPECT_NE(refusal(unordered).find("c.json: brush_lag.table[2]: descents must increase"),
            std::string::npos)
      << refusal(unordered);
  json negative = j;
  negative["brush_lag"]["table"][1][1] = -1.0;
  EXPECT_NE(refusal(negative).find("brush_lag.table[1]"), std::string::npos) << refusal(negative);
  json one = j;
  one["brush_lag"]["table"] = json::array({json::array({1.0, 1.0})});
  EXPECT_NE(refusal(one).find("at least two"), std::string::npos) << refusal(one);
}

TEST(Calibration, PaperPlaneFollowsATiltedTable) {
  const PaperPlane p =
      fit_paper_plane({{200, -50, -20.0}, {260, -50, -17.0}, {260, 50, -15.0}, {200, 50, -18.0}});
  // z = a x + b y + c through the four probes (least squares): the corners' mean and slopes.
  EXPECT_NEAR(p.z({230, 0}), -17.5, 1e-9);
  EXPECT_NEAR(p.a, 3.0 / 60.0, 1e-9);
  EXPECT_NEAR(p.b, 2.0 / 100.0, 1e-9);
  EXPECT_THROW(fit_paper_plane({{0, 0, 0}, {1, 1, 0}, {2, 2, 0}}), Error);  // on one line
  EXPECT_THROW(fit_paper_plane({{0, 0, 0}, {1, 0, 0}}), Error);
}

TEST(Calibration, MalformedFilesNameTheField) {
  const json good = json::parse(calibration_to_json(Calibration{}));
  const auto with = [&](auto change) {
    json j = good;
    change(j);
    return j.dump();
  };
  const std::vector<std::pair<std::string, std::string>> cases{
      {"{", "not valid JSON"},
      {with([](json& j) { j["suiboku_calibration"] = 2; }), "suiboku_calibration"},
      {with([](json& j) { j.erase("descent_table"); }), "descent_table"},
      {with([](json& j) {
         j["descent_table"] = {{2.0, 3.0}};
       }),
       "descent_table: the descent fit needs"},
      {with([](json& j) {
         j["paper_probes"] = {{0, 0, 0}, {1, 1, 0}, {2, 2, 0}};
       }),
       "paper_probes: the probed"},
      {with([](json& j) {
         j["paper_rect"] = {280, 180, -60, 60};
       }),
       "paper_rect"},
      {with([](json& j) { j["drawing_speed_mm_s"] = 200; }),
       "drawing_speed_mm_s: must lie in [50, 120]"},
      {with([](json& j) { j["light_ink"].erase("radius_mm"); }), "light_ink: radius_mm: missing"},
      {with([](json& j) { j["tool_offset"] = "59.7"; }), "tool_offset"},
      {with([](json& j) {
         j["monotone_table"] = {{2.0, 3.0}};
       }),
       "monotone_table: needs at least two"},
      {with([](json& j) {
         j["monotone_table"] = {{2.0, 3.0}, {4.0, 3.0}};
       }),
       "monotone_table[1]: descent and width must both increase"},
  };
  for (const auto& [text, expected] : cases) {
    try {
      parse_calibration(text, "cal.json");
      ADD_FAILURE() << "parsed: " << expected;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("cal.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(load_calibration("/nonexistent/cal.json"), Error);
}
