#include "dobot/draw_session.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "core/base/error.hpp"
#include "core/io/text_file.hpp"
#include "core/planning/draw_journal.hpp"
#include "tests/dobot/engine_link.hpp"
#include "tests/support/strokes.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;
using namespace suiboku::dobot;

namespace {

std::vector<Eigen::Vector3d> drawn(const SimulatedDobot& sim) {
  std::vector<Eigen::Vector3d> out;
  for (const ExecutedCommand& e : sim.trace())
    if (e.id == id::kCpCmd && e.moved) out.push_back(e.to);
  return out;
}

std::vector<Eigen::Vector3d> planned(const RobotProgram& p, std::size_t from = 0) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t k = from; k < p.motions.size(); ++k)
    if (p.motions[k].kind == MotionKind::Draw) out.push_back(p.motions[k].target);
  return out;
}

void expect_same(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_LT((a[i] - b[i]).norm(), 1e-3) << i;
}

struct Fixture {
  test::TempDir dir;
  Calibration c;
  RobotProgram program = plan_program(test::wavy_strokes(InkStyle::NoutanThick, 3), c);
  DrawSessionOptions options() const {
    DrawSessionOptions o;
    o.journal = dir.file("journal");
    o.client.stall_s = 1.0;
    o.client.poll_ms = 1;
    return o;
  }
  DrawJournal journal() const {
    return parse_journal(read_text_file(dir.file("journal")), "journal");
  }
  // Events that ask the session's client to pause once `due(progress, strokes done)` holds.
  DrawSessionEvents pausing_when(std::function<bool(const DrawProgress&, int)> due) {
    DrawSessionEvents ev;
    ev.client_ready = [this](DobotClient& c) { client = &c; };
    ev.progress = [this, due](const DrawProgress& g, int done, int, const Eigen::Vector3d&) {
      if (due(g, done)) client->request_pause();
    };
    return ev;
  }
  DobotClient* client = nullptr;
};

// Events that collect the session's notes into `notes`, a line each.
DrawSessionEvents noting(std::string& notes) {
  DrawSessionEvents ev;
  ev.note = [&notes](const std::string& n) { notes += n + "\n"; };
  return ev;
}

}  // namespace

TEST(DrawSession, APowerCycledArmProvesNothingAndTheUnprovenStrokesAreRedrawn) {
  Fixture f;
  SimulatedDobot first;
  test::EngineLink link1(first);
  const DrawSessionEvents pause_after_first =
      f.pausing_when([](const DrawProgress&, int done) { return done >= 1; });
  const DrawSessionResult r1 =
      run_draw_session(link1, f.program, f.c, f.options(), pause_after_first);
  ASSERT_EQ(r1.outcome, DrawOutcome::Paused);
  const DrawJournal j = f.journal();
  ASSERT_FALSE(j.complete);
  ASSERT_GT(j.done_motions, 0u);
  // The first arm drew a prefix of the plan, at least what the journal proves.
  const auto all = planned(f.program), first_drawn = drawn(first);
  ASSERT_GE(first_drawn.size(), all.size() - planned(f.program, j.done_motions).size());
  ASSERT_LE(first_drawn.size(), all.size());
  expect_same(first_drawn, {all.begin(), all.begin() + static_cast<long>(first_drawn.size())});
  // A freshly powered arm: index 0, clock 0.
  SimulatedDobot fresh;
  test::EngineLink link2(fresh);
  DrawSessionOptions o = f.options();
  o.resume = true;
  std::string notes;
  const DrawSessionResult r2 = run_draw_session(link2, f.program, f.c, o, noting(notes));
  EXPECT_EQ(r2.outcome, DrawOutcome::Finished);
  EXPECT_FALSE(r2.already_complete);
  EXPECT_NE(notes.find("per the journal: the Dobot restarted since"), std::string::npos) << notes;
  expect_same(drawn(fresh), planned(f.program, j.done_motions));
  EXPECT_TRUE(f.journal().complete);
}

TEST(DrawSession, AStuckQueueIsForceStoppedClearedAndContinuedFromTheFirstUnprovenMotion) {
  Fixture f;
  SimulatedDobot sim;
  test::EngineLink link(sim);
  // One queued PTP speed change arrives as a crawl (a valid frame, as damage past the checksum
  // could make it): the arm would take days for its next move.
  bool slowed = false;
  link.to_device = [&](std::vector<std::uint8_t> b) {
    if (!slowed && b.size() > 6 && b[3] == id::kPtpCoordinateParams && b[4] == kQueuedSet) {
      Frame crawl = set_ptp_coordinate_params(1e-3f, 1e-3f, 1e-3f, 1e-3f, true);
      b = encode(crawl);
      slowed = true;
    }
    return b;
  };
  std::string notes;
  const DrawSessionResult r = run_draw_session(link, f.program, f.c, f.options(), noting(notes));
  ASSERT_TRUE(slowed);
  EXPECT_EQ(r.outcome, DrawOutcome::Finished);
  EXPECT_EQ(r.recoveries, 1);
  EXPECT_NE(notes.find("stuck"), std::string::npos) << notes;
  expect_same(drawn(sim), planned(f.program));  // nothing lost, nothing twice
}

TEST(DrawSession, APauseDuringTheResumeWaitSendsNothing) {
  Fixture f;
  SimulatedDobot sim;
  test::EngineLink link(sim);
  const DrawSessionEvents stop_early =
      f.pausing_when([](const DrawProgress& g, int) { return g.motions_done >= 5; });
  ASSERT_EQ(run_draw_session(link, f.program, f.c, f.options(), stop_early).outcome,
            DrawOutcome::Paused);
  const std::uint64_t taken = sim.taken_index();
  DrawSessionOptions o = f.options();
  o.resume = true;
  DrawSessionEvents pause_at_once;
  pause_at_once.client_ready = [](DobotClient& c) { c.request_pause(); };  // Ctrl-C already
  EXPECT_EQ(run_draw_session(link, f.program, f.c, o, pause_at_once).outcome, DrawOutcome::Paused);
  EXPECT_EQ(sim.taken_index(), taken);
}

TEST(DrawSession, AResumeWithoutItsJournalOrOfAnotherProgramIsRefusedWithoutResumeAdvice) {
  Fixture f;
  SimulatedDobot sim;
  test::EngineLink link(sim);
  DrawSessionOptions o = f.options();
  o.resume = true;
  try {
    run_draw_session(link, f.program, f.c, o);
    FAIL() << "resumed without a journal";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(o.journal.string()), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
  }
  ASSERT_EQ(run_draw_session(link, f.program, f.c, f.options()).outcome, DrawOutcome::Finished);
  EXPECT_FALSE(resumable_drawing(o.journal, f.program));  // complete
  const RobotProgram other = plan_program(test::wavy_strokes(InkStyle::NoutanThick, 2), f.c);
  try {
    run_draw_session(link, other, f.c, o);
    FAIL() << "resumed another program's journal";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("program_sha256: the journal is of another program"),
              std::string::npos)
        << e.what();
  }
}
