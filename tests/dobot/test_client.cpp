// The client against dobot-sim over its pseudo-terminal.
#include "dobot/client.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/base/error.hpp"
#include "core/robot/resume.hpp"
#include "dobot/pty.hpp"
#include "tests/support/sim_process.hpp"
#include "tests/support/strokes.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;
using namespace suiboku::dobot;

namespace {

Motion move_to(MotionKind kind, double x, double y, double z, double speed) {
  Motion m;
  m.kind = kind;
  m.target = {x, y, z};
  m.speed_mm_s = speed;
  return m;
}

}  // namespace

TEST(DobotClient, DrawsAProgramAndStopsWithTheAlarmsName) {
  test::TempDir dir;
  const Calibration c;
  test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                       {"--time-scale", "20", "--trace", dir.file("trace.json").string()});
  auto link = open_link(sim.port());
  DobotClient client(*link);
  client.connect(c);
  // A short program: travel, lower, a CP run, lift.
  RobotProgram p;
  p.motions = {move_to(MotionKind::Travel, 230, 0, 5, 150),
               move_to(MotionKind::Lower, 230, 0, -25, 150)};
  for (int k = 1; k <= 20; ++k) p.motions.push_back(move_to(MotionKind::Draw, 230 + k, 0, -25, 80));
  p.motions.push_back(move_to(MotionKind::Lift, 250, 0, 5, 150));
  std::size_t calls = 0, last_done = 0;
  DrawListener listener;
  listener.progress = [&](const DrawProgress& g) {
    ++calls;
    EXPECT_EQ(g.motions, p.motions.size());
    EXPECT_GT(g.motions_done, last_done);  // progress only moves forward
    last_done = g.motions_done;
  };
  EXPECT_EQ(client.draw(p, c, listener), DrawOutcome::Finished);
  EXPECT_GE(calls, 1u);
  EXPECT_EQ(last_done, p.motions.size());
  EXPECT_TRUE(client.alarms().empty());
  // A target the arm cannot reach (bypassing the planner's check, which would refuse it): the
  // simulated arm latches "plan: inverse calc (unreachable)" and the client stops naming it.
  RobotProgram bad;
  bad.motions = {move_to(MotionKind::Travel, 400, 0, 5, 150),
                 move_to(MotionKind::Travel, 230, 0, 5, 150)};
  try {
    client.draw(bad, c);
    FAIL() << "drew past an alarm";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("plan: inverse calc (unreachable)"), std::string::npos)
        << e.what();
  }
  link.reset();
  EXPECT_EQ(sim.stop(), 0);
  const auto trace = nlohmann::json::parse(test::read_text(dir.file("trace.json")))["commands"];
  std::size_t moved = 0;
  for (const auto& t : trace) moved += t["moved"].get<bool>();
  EXPECT_EQ(moved, p.motions.size());
  EXPECT_EQ(trace.back()["alarm"], 0x11);
}

TEST(DobotClient, ASilentDeviceIsATimeoutNotAHang) {
  // A pseudo-terminal nobody answers on.
  PseudoTerminal silent;
  auto link = open_link(silent.slave_path());
  ClientOptions o;
  o.reply_timeout_ms = 200;
  o.max_attempts = 3;
  DobotClient client(*link, o);
  try {
    client.request(get_pose());
    FAIL() << "got a reply from nobody";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("stopped answering (3 requests in a row got no reply "
                                         "within 200 ms)"),
              std::string::npos)
        << e.what();
  }
  // The request went out once, then the resync's three markers: gets with IDs of their own.
  std::vector<std::uint8_t> wire;
  for (auto b = silent.read(100); !b.empty(); b = silent.read(50))
    wire.insert(wire.end(), b.begin(), b.end());
  FrameParser parser;
  parser.feed(wire);
  std::vector<Frame> sent;
  while (auto f = parser.next()) sent.push_back(*f);
  ASSERT_EQ(sent.size(), 4u);
  EXPECT_EQ(sent[0], get_pose());
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_EQ(sent[i].ctrl, kGet);
    EXPECT_NE(sent[i].id, id::kPose);
  }
  EXPECT_NE(sent[1].id, sent[2].id);
  test::TempDir dir;
  EXPECT_THROW(open_link(dir.file("no-such-port").string()), Error);
}

namespace {

// The CP targets the simulated arm executed, in order.
std::vector<Eigen::Vector3d> executed_draws(const std::filesystem::path& trace) {
  std::vector<Eigen::Vector3d> out;
  const auto doc = nlohmann::json::parse(test::read_text(trace));  // kept: the loop refers into it
  for (const auto& t : doc["commands"])
    if (t["id"] == id::kCpCmd && t["moved"].get<bool>())
      out.emplace_back(t["to"][0].get<double>(), t["to"][1].get<double>(),
                       t["to"][2].get<double>());
  return out;
}

std::vector<Eigen::Vector3d> planned_draws(const RobotProgram& p) {
  std::vector<Eigen::Vector3d> out;
  for (const Motion& m : p.motions)
    if (m.kind == MotionKind::Draw) out.push_back(m.target);
  return out;
}

void expect_same_path(const std::vector<Eigen::Vector3d>& executed,
                      const std::vector<Eigen::Vector3d>& planned) {
  ASSERT_EQ(executed.size(), planned.size());
  for (std::size_t i = 0; i < planned.size(); ++i)
    ASSERT_LT((executed[i] - planned[i]).norm(), 1e-3) << i;  // float32 on the wire
}

}  // namespace

TEST(DobotClient, LostAndLateAcksAreReconciledNeverBlindlyResent) {
  test::TempDir dir;
  const Calibration c;
  const RobotProgram p = plan_program(test::wavy_strokes(InkStyle::NoutanThick, 2), c);
  test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                       {"--time-scale", "50", "--corrupt-rate", "0.01", "--reply-delay", "0:25",
                        "--seed", "11", "--trace", dir.file("trace.json").string()});
  auto link = open_link(sim.port());
  ClientOptions o;
  o.reply_timeout_ms = 20;
  DobotClient client(*link, o);
  client.connect(c);
  EXPECT_EQ(client.draw(p, c), DrawOutcome::Finished);
  const LinkStats s = client.stats();
  std::cout << "timeouts " << s.timeouts << ", lost acks " << s.lost_acks << ", resent " << s.resent
            << ", late replies " << s.stale_replies << "\n";
  EXPECT_GT(s.lost_acks, 0u);  // taken, ack lost: counted, not sent again
  EXPECT_GT(s.resent, 0u);     // never taken: sent again
  link.reset();
  ASSERT_EQ(sim.stop(), 0);
  expect_same_path(executed_draws(dir.file("trace.json")), planned_draws(p));
}

TEST(DobotClient, PauseStopsAtAStrokeEndEmergencyStopAtOnce) {
  test::TempDir dir;
  const Calibration c;
  const RobotProgram p = plan_program(test::wavy_strokes(InkStyle::NoutanThick, 3), c);
  test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                       {"--time-scale", "20", "--trace", dir.file("trace.json").string()});
  auto link = open_link(sim.port());
  DobotClient client(*link);
  client.connect(c);
  std::size_t done = 0;
  DrawListener pause_after_first;
  pause_after_first.stroke_finished = [&](std::size_t d) {
    if (!done) client.request_pause();
    done = d;
  };
  ASSERT_EQ(client.draw(p, c, pause_after_first), DrawOutcome::Paused);
  // Everything sent was executed, and it ended at a stroke's end: the brush is up.
  EXPECT_EQ(client.executed_index(), client.taken_index());
  ASSERT_GT(done, 0u);
  EXPECT_EQ(p.motions[done - 1].kind, MotionKind::Lift);
  EXPECT_LT(done, p.motions.size());
  // Resumed from there, the whole path is drawn once.
  const ResumedProgram rest = resume_program(p, done, client.position(), c);
  client.connect(c);
  ASSERT_EQ(client.draw(rest.program, c), DrawOutcome::Finished);
  // Emergency stop: the queue is force-stopped and cleared at once.
  DrawListener stop_soon;
  stop_soon.progress = [&](const DrawProgress& g) {
    if (g.motions_done >= 30) client.emergency_stop();
  };
  client.connect(c);
  ASSERT_EQ(client.draw(p, c, stop_soon), DrawOutcome::Stopped);
  EXPECT_EQ(client.taken_index(), client.executed_index());  // nothing left queued
  link.reset();
  ASSERT_EQ(sim.stop(), 0);
  const auto executed = executed_draws(dir.file("trace.json"));
  const auto planned = planned_draws(p);
  ASSERT_GE(executed.size(), planned.size());
  expect_same_path({executed.begin(), executed.begin() + static_cast<long>(planned.size())},
                   planned);
  EXPECT_LT(executed.size(), 2 * planned.size());  // the stopped run did not finish
}
