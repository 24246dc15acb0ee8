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
  std::size_t calls = 0;
  client.draw(p, c, [&](const DrawProgress& g) {
    ++calls;
    EXPECT_EQ(g.motions, p.motions.size());
  });
  EXPECT_EQ(calls, p.motions.size());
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
  DobotClient client(*link, o);
  try {
    client.request(get_pose());
    FAIL() << "got a reply from nobody";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did not answer command 10 within 200 ms"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(silent.read(100).size(), 6u);  // the request did go out
  test::TempDir dir;
  EXPECT_THROW(open_link(dir.file("no-such-port").string()), Error);
}
