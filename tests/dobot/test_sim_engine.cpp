#include "dobot/sim_engine.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/robot/trapezoid.hpp"

using namespace suiboku;
using namespace suiboku::dobot;

namespace {

// Sends frames, returns the frames answered.
std::vector<Frame> send(SimulatedDobot& sim, const std::vector<Frame>& frames) {
  std::vector<std::uint8_t> bytes;
  for (const Frame& f : frames) {
    const auto b = encode(f);
    bytes.insert(bytes.end(), b.begin(), b.end());
  }
  FrameParser p;
  p.feed(sim.receive(bytes));
  std::vector<Frame> out;
  while (auto f = p.next()) out.push_back(*f);
  return out;
}

Frame one(SimulatedDobot& sim, const Frame& f) {
  const auto r = send(sim, {f});
  EXPECT_EQ(r.size(), 1u);
  return r.empty() ? Frame{} : r[0];
}

}  // namespace

TEST(SimulatedDobot, AnswersEveryWellFormedFrameOnceEchoingIdAndCtrl) {
  SimulatedDobot sim;
  const std::vector<Frame> frames{get_pose(),
                                  get_alarms(),
                                  queue_start(),
                                  set_ptp_common_params(50, 50, false),
                                  set_ptp_cmd(PtpMode::MovlXyz, 230, 0, 0, 0),
                                  get_queue_current_index()};
  const auto replies = send(sim, frames);
  ASSERT_EQ(replies.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(replies[i].id, frames[i].id);
    EXPECT_EQ(replies[i].ctrl, frames[i].ctrl);
  }
  EXPECT_EQ(replies[0].params.size(), 32u);  // pose: 8 floats
  EXPECT_EQ(replies[1].params.size(), 16u);  // alarm bitmap
  EXPECT_TRUE(replies[3].params.empty());    // immediate set: no params
  EXPECT_EQ(decode_queued_index(replies[4]), 1u);
  // A bad checksum gets no reply at all.
  auto bad = encode(get_pose());
  bad.back() ^= 1;
  EXPECT_TRUE(sim.receive(bad).empty());
}

TEST(SimulatedDobot, QueueRunsOnlyAfterStartExecAndIndicesCountFinishedCommands) {
  SimulatedDobot sim;
  std::uint64_t last = 0;
  for (int k = 0; k < 5; ++k) {
    const std::uint64_t i =
        decode_queued_index(one(sim, set_ptp_cmd(PtpMode::MovlXyz, 200.0f + 5.0f * k, 0, 0, 0)));
    EXPECT_EQ(i, last + 1);
    last = i;
  }
  sim.advance(10.0);
  EXPECT_EQ(decode_queued_index(one(sim, get_queue_current_index())), 0u);  // not started
  EXPECT_EQ(sim.queued(), 5u);
  one(sim, queue_start());
  sim.run_until_idle();
  EXPECT_EQ(decode_queued_index(one(sim, get_queue_current_index())), 5u);
  const Pose p = decode_pose(one(sim, get_pose()));
  EXPECT_NEAR(p.x, 220.0f, 1e-3);
  EXPECT_NEAR(p.z, 0.0f, 1e-3);
  // Indices go on after a clear.
  one(sim, queue_clear());
  EXPECT_EQ(decode_queued_index(one(sim, set_wait_cmd(10))), 6u);
}

TEST(SimulatedDobot, FullQueueTakesNoMoreAndReportsItsLeftSpace) {
  SimOptions o;
  o.queue_capacity = 32;
  SimulatedDobot sim(o);
  for (int k = 0; k < 32; ++k) ASSERT_EQ(send(sim, {set_wait_cmd(1)}).size(), 1u);
  EXPECT_EQ(decode_left_space(one(sim, get_queue_left_space())), 0u);
  EXPECT_TRUE(send(sim, {set_wait_cmd(1)}).empty());  // no ack, dropped
  EXPECT_EQ(sim.queued(), 32u);
}

TEST(SimulatedDobot, UnreachableTargetsLatchTheRealAlarmUntilCleared) {
  SimulatedDobot sim;
  one(sim, queue_start());
  one(sim, set_ptp_cmd(PtpMode::MovlXyz, 400, 0, 0, 0));  // beyond reach
  one(sim, set_ptp_cmd(PtpMode::MovlXyz, 220, 0, 0, 0));
  sim.run_until_idle();
  EXPECT_EQ(decode_alarms(one(sim, get_alarms())), std::vector<int>{0x11});
  EXPECT_EQ(sim.queued(), 1u);  // the queue stopped
  EXPECT_EQ(decode_queued_index(one(sim, get_queue_current_index())), 0u);
  // Cleared by ID 20 (rw = 1) …
  one(sim, clear_alarms());
  EXPECT_TRUE(decode_alarms(one(sim, get_alarms())).empty());
  // … and, as doc-based clients send it, by ID 21.
  one(sim, set_ptp_cmd(PtpMode::MovlXyz, 0, 0, -300, 0));
  one(sim, queue_start());
  sim.run_until_idle();
  EXPECT_FALSE(decode_alarms(one(sim, get_alarms())).empty());
  one(sim, Frame{id::kClearAlarmsDoc, kSet, {}});
  EXPECT_TRUE(decode_alarms(one(sim, get_alarms())).empty());
}

TEST(SimulatedDobot, BlendedCpRunIsOneTrapezoidAndToleratedVariantsWork) {
  SimulatedDobot sim;
  one(sim, set_end_effector_params(59.7f, 0, 0, false));  // a brush holder: x up to 300 reachable
  one(sim, set_cp_params(400, 80, 400, false, false));
  one(sim, set_ptp_cmd(PtpMode::MovlXyz, 200, 0, -20, 0));
  one(sim, queue_start());
  sim.run_until_idle();
  const double t0 = sim.time();
  one(sim, queue_stop());
  // Ten CP points along x, queued before the run starts: one run of 100 mm.
  for (int k = 1; k <= 10; ++k) one(sim, set_cp_cmd(true, 200.0f + 10.0f * k, 0, -20, 80));
  one(sim, queue_start());
  sim.run_until_idle();
  EXPECT_NEAR(sim.time() - t0, trapezoid(100.0, 80.0, 400.0).duration(), 1e-6);
  EXPECT_NEAR(sim.position().x(), 300.0, 1e-3);
  // A 14-byte CP command (pydobot) and an empty HOME frame are accepted too.
  Frame short_cp = set_cp_cmd(true, 290, 10, -20, 0);
  short_cp.params.resize(14);
  EXPECT_EQ(send(sim, {short_cp, Frame{id::kHomeCmd, kQueuedSet, {}}}).size(), 2u);
  sim.run_until_idle();
  EXPECT_EQ(sim.trace().back().id, id::kHomeCmd);
  EXPECT_TRUE(sim.trace().back().moved);
  EXPECT_NEAR(sim.trace()[sim.trace().size() - 2].to.y(), 10.0, 1e-3);
}

TEST(SimulatedDobot, CpCommandsArrivingBeforeTheRunSlowsDownJoinIt) {
  // A client keeping only eight CP commands (16 mm) ahead — more than the 8 mm the arm needs to
  // stop from 80 mm/s at 400 mm/s² — gets the whole stroke as one trapezoid.
  SimulatedDobot sim;
  one(sim, set_end_effector_params(59.7f, 0, 0, false));
  one(sim, set_cp_params(400, 80, 400, false, false));
  one(sim, set_ptp_cmd(PtpMode::MovlXyz, 200, 0, -20, 0));
  one(sim, queue_start());
  sim.run_until_idle();
  const double t0 = sim.time();
  int sent = 0;
  for (; sent < 8; ++sent) one(sim, set_cp_cmd(true, 200.0f + 2.0f * (sent + 1), 0, -20, 80));
  while (sent < 50) {
    sim.advance(0.01);  // 10 ms of arm time between client polls
    while (sim.queued() < 8 && sent < 50) {
      ++sent;
      one(sim, set_cp_cmd(true, 200.0f + 2.0f * sent, 0, -20, 80));
    }
  }
  sim.run_until_idle();
  EXPECT_NEAR(sim.time() - t0, trapezoid(100.0, 80.0, 400.0).duration(), 1e-6);
  EXPECT_NEAR(sim.position().x(), 300.0, 1e-3);
  // A client that stops sending: the arm finishes what it has, and stops there.
  const double t1 = sim.time();
  for (int k = 1; k <= 3; ++k) one(sim, set_cp_cmd(true, 300.0f - 2.0f * k, 0, -20, 80));
  sim.run_until_idle();
  EXPECT_NEAR(sim.time() - t1, trapezoid(6.0, 80.0, 400.0).duration(), 1e-6);
}

TEST(SimulatedDobot, ReportsRAndJ4AsTheArmDoes) {
  SimulatedDobot sim;
  one(sim, queue_start());
  // A Cartesian PTP target's r is the tool's yaw: J4 = r − J1.
  one(sim, set_ptp_cmd(PtpMode::MovlXyz, 200, 100, 0, 40));
  sim.run_until_idle();
  Pose p = decode_pose(one(sim, get_pose()));
  const double j1 = std::atan2(100.0, 200.0) * 180.0 / M_PI;
  EXPECT_NEAR(p.j1, j1, 1e-3);
  EXPECT_NEAR(p.r, 40.0, 1e-3);
  EXPECT_NEAR(p.j4, 40.0 - j1, 1e-3);
  // A CP move keeps the servo: r follows J1.
  one(sim, set_cp_cmd(true, 200, -100, 0, 50));
  sim.run_until_idle();
  p = decode_pose(one(sim, get_pose()));
  EXPECT_NEAR(p.j4, 40.0 - j1, 1e-3);
  EXPECT_NEAR(p.r, p.j1 + p.j4, 1e-3);
  EXPECT_NEAR(p.j1, -j1, 1e-3);
  // A servo angle beyond its range is a joint-limit alarm, and the arm stays.
  one(sim, set_ptp_cmd(PtpMode::MovlXyz, 200, 0, 0, 170));
  sim.run_until_idle();
  EXPECT_EQ(sim.alarms(), std::vector<int>{0x12});
}

TEST(SimulatedDobot, StoresParameterSetsAsSentAndIgnoresShortOnes) {
  SimulatedDobot sim;
  const Frame set = set_ptp_coordinate_params(120, 60, 300, 150, false);
  one(sim, set);
  const Frame held = one(sim, Frame{id::kPtpCoordinateParams, kGet, {}});
  EXPECT_EQ(held.params, set.params);
  Frame cut = set_cp_params(10, 20, 30, false, false);
  const Frame before = one(sim, Frame{id::kCpParams, kGet, {}});
  cut.params.resize(5);
  EXPECT_TRUE(one(sim, cut).params.empty());  // answered like any immediate set …
  EXPECT_EQ(one(sim, Frame{id::kCpParams, kGet, {}}).params, before.params);  // … changed nothing
  EXPECT_EQ(sim.malformed_frames(), 1u);
  // GetDeviceTime counts milliseconds of simulated time since power-on.
  sim.advance(2.5);
  EXPECT_EQ(Reader(one(sim, Frame{id::kDeviceTime, kGet, {}}).params).u32(), 2500u);
}

TEST(SimulatedDobot, JogsAtTheJogVelocityUntilStoppedAndTracksR) {
  SimulatedDobot sim;
  const float v[4] = {20, 10, 5, 30}, a[4] = {50, 50, 50, 50};
  one(sim, set_jog_coordinate_params(v, a, false));
  one(sim, set_jog_common_params(50, 100, false));  // half speed
  const Eigen::Vector3d start = sim.position();
  one(sim, set_jog_cmd(false, 5));  // Z +
  sim.advance(2.0);
  EXPECT_NEAR(sim.position().z() - start.z(), 2.0 * 5.0 * 0.5, 1e-6);
  EXPECT_NEAR((sim.position() - start).head<2>().norm(), 0.0, 1e-6);
  one(sim, set_jog_cmd(false, 0));  // stop
  const Eigen::Vector3d stopped = sim.position();
  sim.advance(1.0);
  EXPECT_NEAR((sim.position() - stopped).norm(), 0.0, 1e-9);
  one(sim, set_jog_cmd(false, 2));  // X −, for 1 s: 10 mm
  sim.advance(1.0);
  one(sim, set_jog_cmd(false, 0));
  EXPECT_NEAR(sim.position().x() - stopped.x(), -10.0, 1e-6);
  // The jogs are in the trace as straight moves (id 73): one record per straight jog.
  ASSERT_EQ(sim.trace().size(), 2u);
  EXPECT_EQ(sim.trace()[0].id, id::kJogCmd);
  EXPECT_NEAR(sim.trace()[0].to.z() - sim.trace()[0].from.z(), 5.0, 1e-6);
  // R turns the servo: r = J1 + J4 grows at 15 °/s.
  const double r0 = decode_pose(one(sim, get_pose())).r;
  one(sim, set_jog_cmd(false, 7));
  sim.advance(2.0);
  one(sim, set_jog_cmd(false, 0));
  const Pose p = decode_pose(one(sim, get_pose()));
  EXPECT_NEAR(p.r - r0, 30.0, 1e-3);
  EXPECT_NEAR(p.r, p.j1 + p.j4, 1e-3);
  // A joint jog turns J1 alone, and a jog out of the workspace stops at its edge.
  const float jv[4] = {10, 10, 10, 10};
  one(sim, set_jog_joint_params(jv, a, false));
  const double j1 = decode_pose(one(sim, get_pose())).j1;
  one(sim, set_jog_cmd(true, 1));
  sim.advance(1.0);
  one(sim, set_jog_cmd(true, 0));
  EXPECT_NEAR(decode_pose(one(sim, get_pose())).j1 - j1, 5.0, 1e-3);
  one(sim, set_jog_cmd(false, 1));  // X + at 10 mm/s for a minute: far beyond reach
  sim.advance(60.0);
  const Eigen::Vector3d edge = sim.position();
  EXPECT_LT(edge.norm(), 345.0);  // the arm's reach: 135 + 147 + 59.7 mm
  EXPECT_GT(edge.x(), stopped.x() + 30.0);
  sim.advance(5.0);
  EXPECT_NEAR((sim.position() - edge).norm(), 0.0, 1e-9);
  EXPECT_TRUE(sim.alarms().empty());
}
