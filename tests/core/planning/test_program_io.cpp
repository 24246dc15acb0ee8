// core/planning/program_io.cpp: the program file (RobotProgram ↔ JSON).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iterator>

#include <nlohmann/json.hpp>

#include "core/base/error.hpp"
#include "core/planning/robot_program.hpp"
#include "tests/support/strokes.hpp"

using namespace suiboku;
using nlohmann::json;

namespace {

RobotProgram sample_program() {
  RobotProgram p;
  const MotionKind kinds[] = {MotionKind::Travel, MotionKind::Lower, MotionKind::Draw,
                              MotionKind::Lift,   MotionKind::Dip,   MotionKind::Scrape,
                              MotionKind::Dwell};
  for (int k = 0; k < 7; ++k) {
    Motion m;
    m.kind = kinds[k];
    m.target = {200.0 + k, -10.5 + 0.25 * k, -40.0 + 3 * k};
    m.speed_mm_s = kinds[k] == MotionKind::Dwell ? 0.0 : 10.0 * (k + 1);
    m.duration_s = 0.125 * k;
    m.stroke_id = static_cast<std::uint64_t>(k % 3);
    m.action = k == 4 ? MotionAction::Dip : MotionAction::Stroke;
    p.motions.push_back(m);
  }
  p.summary.strokes = 2;
  p.summary.dips = 1;
  p.summary.drawn_mm = 123.5;
  p.summary.time_s = 9.75;
  p.image_map.s = 0.2;
  p.image_map.centroid_px = {512, 400};
  p.image_map.origin_mm = {230, 0};
  return p;
}

}  // namespace

TEST(ProgramIo, AProgramRoundTripsAndItsFileReadsAsDocumented) {
  const RobotProgram p = sample_program();
  const std::string text = program_to_json(p);
  // The file, read with a plain JSON parser.
  const json j = json::parse(text);
  EXPECT_EQ(j["suiboku_program"], 1);
  ASSERT_EQ(j["motions"].size(), 7u);
  EXPECT_EQ(j["motions"][0]["kind"], "travel");
  EXPECT_EQ(j["motions"][6]["kind"], "dwell");
  EXPECT_EQ(j["motions"][4]["action"], "A_dip");
  EXPECT_EQ(j["summary"]["estimated_time_s"], 9.75);
  EXPECT_EQ(j["image_map"]["scale_mm_per_px"], 0.2);
  // And back.
  const RobotProgram q = parse_program(text, "p.json");
  ASSERT_EQ(q.motions.size(), p.motions.size());
  EXPECT_EQ(program_to_json(q), text);  // nothing lost or changed on the way
  EXPECT_EQ(q.motions[6].kind, MotionKind::Dwell);
  EXPECT_EQ(q.motions[5].target, p.motions[5].target);
  EXPECT_EQ(q.summary.dips, 1);
  EXPECT_EQ(q.image_map.centroid_px, p.image_map.centroid_px);
}

TEST(ProgramIo, ABadMotionKindNamesTheFileAndTheField) {
  json j = json::parse(program_to_json(sample_program()));
  j["motions"][2]["kind"] = "teleport";
  try {
    parse_program(j.dump(), "p.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("p.json"), std::string::npos) << what;
    EXPECT_NE(what.find("kind"), std::string::npos) << what;
  }
  EXPECT_THROW(parse_program("{not json", "p.json"), Error);
}

// Each action is written by its name in the program file and read back.
TEST(ProgramIo, EveryActionIsWrittenByItsNameAndReadBack) {
  const char* const documented[] = {"A_tran", "A_dip", "A_scrape", "stroke",
                                    "pivot",  "lift",  "home",     "resume lift"};
  RobotProgram p = sample_program();
  const Motion model = p.motions[1];
  p.motions.clear();
  for (std::size_t a = 0; a < std::size(documented); ++a) {
    Motion m = model;
    m.action = static_cast<MotionAction>(a);
    p.motions.push_back(m);
  }
  const std::string text = program_to_json(p);
  const json j = json::parse(text);
  for (std::size_t a = 0; a < std::size(documented); ++a)
    EXPECT_EQ(j["motions"][a]["action"], documented[a]);
  const RobotProgram q = parse_program(text, "p.json");
  for (std::size_t a = 0; a < std::size(documented); ++a)
    EXPECT_EQ(q.motions[a].action, static_cast<MotionAction>(a));
}

// A plan led for a bent brush pivots before its strokes; its file reads back as written.
TEST(ProgramIo, ALedPlanWithPivotsRoundTrips) {
  Calibration c;
  c.lag = {0.5, 0.3, 1.0};
  StrokeSet set = test::wavy_strokes(InkStyle::NoutanThick, 2);
  set.strokes[0].shape.points.clear();  // a V: a turn of 90° in the middle
  for (int i = 0; i <= 200; ++i)
    set.strokes[0].shape.points.emplace_back(100.0f + 2.0f * static_cast<float>(i),
                                             500.0f - 2.0f * static_cast<float>(std::abs(i - 100)));
  const RobotProgram p = plan_program(set, c);
  ASSERT_TRUE(std::any_of(p.motions.begin(), p.motions.end(),
                          [](const Motion& m) { return m.action == MotionAction::Pivot; }));
  const std::string text = program_to_json(p);
  EXPECT_EQ(program_to_json(parse_program(text, "led.json")), text);
}
