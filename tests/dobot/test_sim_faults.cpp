// The simulator's fault injection: the wire's byte faults and the device's queue-full modes,
// injected alarm and force-stop trace.
#include "dobot/sim_faults.hpp"

#include <gtest/gtest.h>

#include "dobot/sim_engine.hpp"

using namespace suiboku;
using namespace suiboku::dobot;

TEST(FaultyWire, RatesAreMetErrorsAreIsolatedAndRepliesKeepTheirOrder) {
  WireFaults f;
  f.corrupt_rate = 0.01;
  f.drop_rate = 0.01;
  f.seed = 5;
  FaultyWire wire(f);
  const std::vector<std::uint8_t> clean(200000, 0x55);
  const auto out = wire.to_device(clean);
  // ~1 % dropped; bit errors at ~1 % of the bytes, minus those the 32-byte gap forbids.
  EXPECT_NEAR(static_cast<double>(wire.dropped()) / clean.size(), 0.01, 0.002);
  const double corrupted = static_cast<double>(wire.corrupted()) / clean.size();
  EXPECT_GT(corrupted, 0.005);
  EXPECT_LT(corrupted, 0.01);
  std::size_t last = 0, errors = 0;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i] != 0x55) {
      EXPECT_EQ(__builtin_popcount(out[i] ^ 0x55), 1) << "one bit flipped";
      if (errors++) {
        EXPECT_GT(i - last, 20u);  // isolated (drops between them shorten the gap a little)
      }
      last = i;
    }
  EXPECT_EQ(errors, wire.corrupted());
  // Delayed replies come out in order, each no earlier than its delay.
  WireFaults d;
  d.reply_delay_min_ms = 10;
  d.reply_delay_max_ms = 100;
  FaultyWire late(d);
  for (std::uint8_t k = 0; k < 50; ++k) late.from_device(std::vector<std::uint8_t>{k}, 0.001 * k);
  EXPECT_TRUE(late.due(0.009).empty());
  std::vector<std::uint8_t> got;
  for (double t = 0.0; t < 0.3; t += 0.001) {
    const auto b = late.due(t);
    got.insert(got.end(), b.begin(), b.end());
  }
  ASSERT_EQ(got.size(), 50u);
  for (std::uint8_t k = 0; k < 50; ++k) EXPECT_EQ(got[k], k);
  // Deterministic for a seed.
  FaultyWire again(f);
  EXPECT_EQ(again.to_device(clean), out);
}

namespace {

std::vector<Frame> answers(SimulatedDobot& sim, const Frame& f) {
  FrameParser p;
  p.feed(sim.receive(encode(f)));
  std::vector<Frame> out;
  while (auto r = p.next()) out.push_back(*r);
  return out;
}

}  // namespace

TEST(SimulatedDobot, QueueFullModesInjectedAlarmAndForceStop) {
  for (const QueueFullMode mode : {QueueFullMode::NoAck, QueueFullMode::AckAndDrop}) {
    SimOptions o;
    o.queue_capacity = 4;
    o.when_full = mode;
    SimulatedDobot sim(o);
    for (int k = 0; k < 4; ++k) ASSERT_EQ(answers(sim, set_wait_cmd(1000)).size(), 1u);
    const auto fifth = answers(sim, set_wait_cmd(1000));
    EXPECT_EQ(fifth.size(), mode == QueueFullMode::NoAck ? 0u : 1u);
    if (!fifth.empty()) {
      EXPECT_EQ(decode_queued_index(fifth[0]), 5u);  // acked …
    }
    EXPECT_EQ(sim.queued(), 4u);  // … and dropped
    EXPECT_EQ(sim.taken_index(), 4u);
    // The command in progress still holds its slot: executed + capacity − left = last taken.
    answers(sim, queue_start());
    sim.advance(1.5);
    EXPECT_EQ(sim.executed_index(), 1u);
    const auto left = decode_left_space(answers(sim, get_queue_left_space()).at(0));
    EXPECT_EQ(sim.executed_index() + (4 - left), sim.taken_index());
    // Force stop: the motion stops where it is, recorded as interrupted; clear empties the queue.
    answers(sim, set_ptp_cmd(PtpMode::MovlXyz, 230, 0, 0, 0));
    answers(sim, queue_force_stop());
    answers(sim, queue_clear());
    EXPECT_EQ(sim.queued(), 0u);
    EXPECT_TRUE(sim.trace().back().interrupted);
    EXPECT_FALSE(sim.trace().back().moved);
  }
  // An injected alarm latches after the given number of finished commands and stops the queue.
  SimOptions o;
  o.inject_alarm_after = 2;
  o.inject_alarm_code = 0x50;
  SimulatedDobot sim(o);
  for (int k = 0; k < 4; ++k) answers(sim, set_wait_cmd(100));
  answers(sim, queue_start());
  sim.run_until_idle(10.0);
  EXPECT_EQ(sim.executed_index(), 2u);
  ASSERT_EQ(sim.alarms().size(), 1u);
  EXPECT_EQ(sim.alarms()[0], 0x50);
  answers(sim, clear_alarms());
  answers(sim, queue_start());
  sim.run_until_idle(10.0);
  EXPECT_EQ(sim.executed_index(), 4u);  // latched once only
}
