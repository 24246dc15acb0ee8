// The client against dobot-sim over its pseudo-terminal.
#include "dobot/client.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "dobot/pty.hpp"
#include "tests/support/sim_process.hpp"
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
