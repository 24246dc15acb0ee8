#include "dobot/resync_padding.hpp"

#include <gtest/gtest.h>

#include "dobot/protocol.hpp"
#include "dobot/sim_engine.hpp"

using namespace suiboku::dobot;

namespace {

// What the client sends that a damaged copy could turn into something else.
std::vector<Frame> frames_sent() {
  return {set_cp_cmd(true, 230.5f, -12.25f, -25.0f, 80.0f),
          set_ptp_cmd(PtpMode::MovlXyz, 200.0f, 0.0f, 10.0f, 0.0f),
          set_ptp_coordinate_params(150, 150, 400, 400, false),
          set_cp_params(400, 80, 400, false, false),
          set_end_effector_params(59.7f, 0, 0, false),
          set_wait_cmd(0),
          get_queue_current_index()};
}

std::size_t replies(SimulatedDobot& sim, const std::vector<std::uint8_t>& bytes) {
  FrameParser p;
  p.feed(sim.receive(bytes));
  std::size_t n = 0;
  while (p.next()) ++n;
  return n;
}

}  // namespace

TEST(ResyncPadding, NoDamagedFrameItFollowsBecomesAValidOne) {
  for (const Frame& f : frames_sent()) {
    const auto bytes = encode(f);
    const auto pad = resync_padding(bytes);
    ASSERT_EQ(pad.size(), kMaxLen + 4);
    EXPECT_EQ(std::count(pad.begin(), pad.end(), kSync), 0);
    std::size_t forms = 0;
    for (const auto& form : damaged_forms(bytes)) {
      FrameParser alone;
      alone.feed(form);
      if (alone.next()) continue;  // accepted before any padding (the checksum's own limit)
      ++forms;
      // The simulated device (the vendor's parser rules) answers nothing for the damaged frame,
      // and then the marker, once.
      SimulatedDobot sim;
      std::vector<std::uint8_t> wire = form;
      wire.insert(wire.end(), pad.begin(), pad.end());
      ASSERT_EQ(replies(sim, wire), 0u) << "frame " << int(f.id) << ", form " << forms;
      EXPECT_EQ(replies(sim, encode(get_device_version())), 1u);
    }
    EXPECT_GT(forms, bytes.size() * (bytes.size() - 1) / 2);  // single and double drops at least
  }
}

TEST(ResyncPadding, ZerosWouldCompleteAFrameThatLostAZero) {
  // The bug the padding exists for: a CP target that lost one 0x00 byte, followed by zeros, is a
  // valid frame with a shifted (corrupted) target.
  const auto bytes = encode(set_cp_cmd(true, 230.0f, 0.0f, -15.0f, 80.0f));
  const auto zero = std::find(bytes.begin() + 5, bytes.end() - 1, 0x00);
  ASSERT_NE(zero, bytes.end() - 1);
  std::vector<std::uint8_t> form(bytes.begin(), zero);
  form.insert(form.end(), zero + 1, bytes.end());
  std::vector<std::uint8_t> zeros = form, padded = form;
  zeros.resize(form.size() + kMaxLen + 4, 0x00);
  const auto pad = resync_padding(bytes);
  padded.insert(padded.end(), pad.begin(), pad.end());
  FrameParser a, b;
  a.feed(zeros);
  const auto forged = a.next();
  ASSERT_TRUE(forged);
  EXPECT_EQ(forged->id, id::kCpCmd);
  EXPECT_NE(forged->params, set_cp_cmd(true, 230.0f, 0.0f, -15.0f, 80.0f).params);
  b.feed(padded);
  EXPECT_FALSE(b.next());
}
