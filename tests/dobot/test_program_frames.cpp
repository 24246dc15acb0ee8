#include "dobot/program_frames.hpp"

#include <gtest/gtest.h>

#include "tests/support/strokes.hpp"

using namespace suiboku;
using namespace suiboku::dobot;

TEST(ProgramFrames, DrawsAreCpRunsTravelIsMovlDwellsAreWaitsInOrder) {
  const Calibration c;
  const RobotProgram p = plan_program(test::wavy_strokes(InkStyle::NoutanThick, 2), c);
  const std::vector<QueuedFrame> frames = queued_frames(p, c);
  ASSERT_GE(frames.size(), p.motions.size());
  std::size_t k = 0;
  double ptp_speed = c.travel_speed_mm_s;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const QueuedFrame& q = frames[i];
    ASSERT_GE(q.motion, k);  // motions in order, each at least one frame
    k = q.motion;
    ASSERT_TRUE(q.frame.queued());
    const Motion& m = p.motions[q.motion];
    Reader r(q.frame.params);
    if (q.frame.id == id::kPtpCoordinateParams) {
      // Only where the speed changes, and right before that motion's move.
      EXPECT_NE(m.speed_mm_s, ptp_speed);
      EXPECT_FLOAT_EQ(r.f32(), static_cast<float>(m.speed_mm_s));
      ptp_speed = m.speed_mm_s;
      ASSERT_LT(i + 1, frames.size());
      EXPECT_EQ(frames[i + 1].frame.id, id::kPtpCmd);
      EXPECT_EQ(frames[i + 1].motion, q.motion);
      continue;
    }
    switch (m.kind) {
      case MotionKind::Draw:
        ASSERT_EQ(q.frame.id, id::kCpCmd);
        EXPECT_EQ(r.u8(), 1);  // absolute
        break;
      case MotionKind::Dwell:
        ASSERT_EQ(q.frame.id, id::kWaitCmd);
        EXPECT_EQ(r.u32(), static_cast<std::uint32_t>(std::lround(m.duration_s * 1000.0)));
        continue;
      default:
        ASSERT_EQ(q.frame.id, id::kPtpCmd);
        EXPECT_EQ(r.u8(), static_cast<std::uint8_t>(PtpMode::MovlXyz));
        break;
    }
    for (int a = 0; a < 3; ++a) EXPECT_FLOAT_EQ(r.f32(), static_cast<float>(m.target[a]));
  }
  EXPECT_EQ(frames.back().motion, p.motions.size() - 1);
  // Deterministic: the same program, the same frames (a resume counts indices by them).
  const auto again = queued_frames(p, c);
  ASSERT_EQ(again.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(again[i].frame, frames[i].frame);
}
