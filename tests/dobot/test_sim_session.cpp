#include "dobot/sim_session.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "dobot/client.hpp"

using namespace suiboku;
using namespace suiboku::dobot;

TEST(SimSession, TraceJsonHoldsEveryExecutedCommand) {
  ExecutedCommand a;
  a.index = 7;
  a.id = id::kCpCmd;
  a.start_s = 1.5;
  a.end_s = 2.0;
  a.from = {200, 0, -20};
  a.to = {201, 0, -20};
  a.moved = true;
  ExecutedCommand b = a;
  b.index = 8;
  b.moved = false;
  b.alarm = 0x11;
  const auto doc = nlohmann::json::parse(trace_to_json({a, b}));
  EXPECT_EQ(doc["dobot_sim_trace"], 1);
  ASSERT_EQ(doc["commands"].size(), 2u);
  EXPECT_EQ(doc["commands"][0]["index"], 7);
  EXPECT_EQ(doc["commands"][0]["to"][0], 201.0);
  EXPECT_EQ(doc["commands"][1]["alarm"], 0x11);
  // A refused command paints nothing; a move on the paper paints.
  const Calibration c;
  EXPECT_TRUE(paint_trace({b}, c).empty());
}

TEST(SimSession, ServesTheEngineOnAPseudoTerminalUntilStopped) {
  SimSessionOptions o;
  o.time_scale = 10.0;
  std::atomic<bool> stop{false};
  std::stringstream out;
  std::thread sim([&] { run_sim_session(o, stop, out); });
  std::string path;
  for (int k = 0; k < 200 && path.empty(); ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::getline(std::stringstream(out.str()), path);
  }
  ASSERT_FALSE(path.empty());
  {
    auto link = open_link(path);
    DobotClient client(*link);
    ASSERT_TRUE(client.connect(Calibration{}));
    EXPECT_TRUE(client.alarms().empty());
    EXPECT_EQ(client.capacity(), 32u);
  }
  stop = true;
  sim.join();
}
