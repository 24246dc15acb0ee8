#include "core/planning/draw_journal.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/base/error.hpp"
#include "tests/support/strokes.hpp"

using namespace suiboku;

namespace {

DrawJournal sample_journal() {
  DrawJournal j;
  j.program = plan_program(test::wavy_strokes(InkStyle::NoutanThick, 2), Calibration{});
  j.program_sha256 = "abc";
  j.strokes = 2;
  j.done_motions = 5;
  j.session.base_index = 100;
  j.session.capacity = 32;
  // Motions 0..n-1 of the session are the program's, one frame each except motion 2 (two).
  std::uint64_t frame = 0;
  for (std::size_t i = 0; i < j.program.motions.size(); ++i) {
    j.session.origin.push_back(static_cast<long>(i));
    frame += i == 2 ? 2 : 1;
    j.session.last_frame.push_back(frame - 1);
  }
  return j;
}

}  // namespace

TEST(Program, JsonRoundTripsAndBadFieldsAreNamed) {
  const RobotProgram p = plan_program(test::wavy_strokes(InkStyle::Kasure, 2), Calibration{});
  const RobotProgram q = parse_program(program_to_json(p), "p.json");
  ASSERT_EQ(q.motions.size(), p.motions.size());
  for (std::size_t i = 0; i < p.motions.size(); ++i) {
    EXPECT_EQ(q.motions[i].kind, p.motions[i].kind);
    EXPECT_LT((q.motions[i].target - p.motions[i].target).norm(), 1e-9);
    EXPECT_EQ(q.motions[i].stroke_id, p.motions[i].stroke_id);
    EXPECT_EQ(q.motions[i].action, p.motions[i].action);
  }
  EXPECT_EQ(program_to_json(q), program_to_json(p));
  auto j = nlohmann::json::parse(program_to_json(p));
  j["motions"][3]["kind"] = "teleport";
  try {
    parse_program(j.dump(), "p.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("p.json: motions[3].kind"), std::string::npos) << e.what();
  }
  j = nlohmann::json::parse(program_to_json(p));
  j["motions"][1]["target"] = {1.0, 2.0};
  EXPECT_THROW(parse_program(j.dump(), "p.json"), Error);
  EXPECT_THROW(parse_program("{", "p.json"), Error);
}

TEST(DrawJournal, RoundTripsAndMapsTheExecutedIndexToMotions) {
  const DrawJournal j = sample_journal();
  const DrawJournal k = parse_journal(journal_to_json(j), "j");
  EXPECT_EQ(journal_to_json(k), journal_to_json(j));
  // The device kept counting: index 100 + f means frames [0, f) executed.
  EXPECT_EQ(motions_done(j, 100), 5u);      // nothing of the session: the journal's own count
  EXPECT_EQ(motions_done(j, 100 + 7), 6u);  // frames 0..6: motions 0..5 (motion 2 has two)
  EXPECT_EQ(motions_done(j, 100 + 3), 5u);  // motions 0..1 and half of 2: no more than recorded
  const std::uint64_t frames = j.session.last_frame.back() + 1;
  EXPECT_EQ(motions_done(j, 100 + frames), j.program.motions.size());
  // A device that lost its count (restarted: index below the base, or past the session's frames).
  EXPECT_EQ(motions_done(j, 3), 5u);
  EXPECT_EQ(motions_done(j, 100 + frames + 10), 5u);
  // Bad journals name the field.
  auto doc = nlohmann::json::parse(journal_to_json(j));
  doc["session"]["origin"][0] = 100000;
  try {
    parse_journal(doc.dump(), "j.journal");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("j.journal: session.origin"), std::string::npos)
        << e.what();
  }
  doc = nlohmann::json::parse(journal_to_json(j));
  doc.erase("done_motions");
  EXPECT_THROW(parse_journal(doc.dump(), "j.journal"), Error);
}
