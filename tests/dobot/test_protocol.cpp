#include "dobot/protocol.hpp"

#include "core/base/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>

using namespace suiboku::dobot;

namespace {

std::vector<std::uint8_t> hex(const std::string& s) {
  std::vector<std::uint8_t> out;
  std::istringstream in(s);
  std::string byte;
  while (in >> byte) out.push_back(static_cast<std::uint8_t>(std::stoul(byte, nullptr, 16)));
  return out;
}

std::vector<Frame> parse_all(FrameParser& p) {
  std::vector<Frame> out;
  while (auto f = p.next()) out.push_back(*f);
  return out;
}

}  // namespace

TEST(DobotProtocol, GoldenFramesFromTheReference) {
  // docs/dobot-magician.md, byte for byte.
  EXPECT_EQ(encode(get_pose()), hex("AA AA 02 0A 00 F6"));
  EXPECT_EQ(encode(set_ptp_cmd(PtpMode::MovlXyz, 250, 0, 0, 0)),
            hex("AA AA 13 54 03 02 00 00 7A 43 00 00 00 00 00 00 00 00 00 00 00 00 EA"));
  EXPECT_EQ(encode(set_ptp_cmd(PtpMode::MovjXyz, 250, 0, 0, 0)),
            hex("AA AA 13 54 03 01 00 00 7A 43 00 00 00 00 00 00 00 00 00 00 00 00 EB"));
  EXPECT_EQ(encode(queue_start()), hex("AA AA 02 F0 01 0F"));
  EXPECT_EQ(encode(queue_clear()), hex("AA AA 02 F5 01 0A"));
  EXPECT_EQ(encode(get_queue_current_index()), hex("AA AA 02 F6 00 0A"));
  EXPECT_EQ(encode(get_alarms()), hex("AA AA 02 14 00 EC"));
  EXPECT_EQ(encode(clear_alarms()), hex("AA AA 02 14 01 EB"));
  // §1.3 float encodings, through a whole frame: SetPTPCommonParams(100, 100).
  EXPECT_EQ(encode(set_ptp_common_params(100.0f, 100.0f, false)),
            hex("AA AA 0A 53 01 00 00 C8 42 00 00 C8 42 98"));  // checksum by hand: 0x100 − (0x53 +
                                                                // 0x01 + 2·(0xC8 + 0x42)) mod 256
}

TEST(DobotProtocol, QueuedReplyCarriesItsIndex) {
  // §1.4: the reply to a queued SetPTPCmd that got index 5.
  FrameParser p;
  p.feed(hex("AA AA 0A 54 03 05 00 00 00 00 00 00 00 A4"));
  const auto frames = parse_all(p);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].id, 84);
  EXPECT_TRUE(frames[0].queued());
  EXPECT_EQ(decode_queued_index(frames[0]), 5u);
}

TEST(DobotProtocol, RepliesDecode) {
  Params pose;
  for (const float v :
       {10.184884f, 177.591187f, 4.056442f, 86.717674f, 86.717674f, 14.331169f, 59.563831f, 0.0f})
    pose.f32(v);
  const Pose p = decode_pose({id::kPose, kGet, pose.bytes});
  EXPECT_FLOAT_EQ(p.y, 177.591187f);
  EXPECT_FLOAT_EQ(p.j3, 59.563831f);
  EXPECT_THROW(decode_pose({id::kPose, kGet, {1, 2, 3}}), suiboku::Error);
  EXPECT_THROW(decode_pose({id::kAlarms, kGet, pose.bytes}), suiboku::Error);
  const Frame alarms{id::kAlarms, kGet, encode_alarms({0x11, 0x48, 3})};
  EXPECT_EQ(decode_alarms(alarms), (std::vector<int>{3, 0x11, 0x48}));
  EXPECT_EQ(alarms.params.size(), 16u);
  EXPECT_EQ(alarm_name(0x11), "plan: inverse calc (unreachable)");
  EXPECT_EQ(alarm_name(0x43), "limit: axis 2 -");
  EXPECT_EQ(alarm_name(0x7C), "alarm 0x7C");
  EXPECT_EQ(decode_left_space({id::kQueueLeftSpace, kGet, Params().u32(29).bytes}), 29u);
}

TEST(DobotProtocol, ParserHandlesSplitConcatenatedCorruptedAndTruncatedInput) {
  std::vector<Frame> sent{get_pose(), set_ptp_cmd(PtpMode::MovlXyz, 200.5f, -10.25f, 30.0f, 0.0f),
                          set_cp_cmd(true, 210.0f, 5.0f, -20.0f, 0.0f), queue_start(),
                          set_wait_cmd(250)};
  std::vector<std::uint8_t> stream;
  for (const Frame& f : sent) {
    const auto b = encode(f);
    stream.insert(stream.end(), b.begin(), b.end());
  }
  // Concatenated, fed one byte at a time (every split).
  {
    FrameParser p;
    std::vector<Frame> got;
    for (const std::uint8_t b : stream) {
      p.feed(std::span(&b, 1));
      while (auto f = p.next()) got.push_back(*f);
    }
    EXPECT_EQ(got, sent);
    EXPECT_EQ(p.dropped_bytes(), 0u);
  }
  // Noise before and between frames, and a frame with a bad checksum: the good ones come out,
  // the bad one does not.
  {
    std::vector<std::uint8_t> noisy{0x00, 0x13, 0xAA, 0x01};
    auto bad = encode(set_ptp_cmd(PtpMode::MovlXyz, 1, 2, 3, 4));
    bad.back() ^= 0x5A;
    noisy.insert(noisy.end(), bad.begin(), bad.end());
    noisy.insert(noisy.end(), stream.begin(), stream.end());
    FrameParser p;
    p.feed(noisy);
    EXPECT_EQ(parse_all(p), sent);
    EXPECT_EQ(p.bad_checksums(), 1u);
    EXPECT_GT(p.dropped_bytes(), 0u);
  }
  // Len ≥ 0xAA is rejected and the parser resyncs on the next frame.
  {
    FrameParser p;
    std::vector<std::uint8_t> b{0xAA, 0xAA, 0xAB, 0x0A, 0x00};
    const auto good = encode(get_pose());
    b.insert(b.end(), good.begin(), good.end());
    p.feed(b);
    const auto frames = parse_all(p);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0], get_pose());
  }
  // Truncated: nothing comes out, nothing is read past the end, and the rest completes it.
  {
    FrameParser p;
    const auto b = encode(sent[1]);
    p.feed(std::span(b.data(), b.size() - 1));
    EXPECT_FALSE(p.next());
    EXPECT_EQ(p.buffered(), b.size() - 1);
    p.feed(std::span(b.data() + b.size() - 1, 1));
    EXPECT_EQ(p.next(), std::optional<Frame>(sent[1]));
  }
  // Random corruption of 1 % of the bytes: every frame that comes out is one that was sent.
  {
    std::mt19937 rng(3);
    std::vector<std::uint8_t> many;
    for (int k = 0; k < 400; ++k) {
      const auto b = encode(sent[static_cast<std::size_t>(k) % sent.size()]);
      many.insert(many.end(), b.begin(), b.end());
    }
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (auto& b : many)
      if (u(rng) < 0.01) b = static_cast<std::uint8_t>(rng());
    FrameParser p;
    p.feed(many);
    std::size_t good = 0;
    while (auto f = p.next()) {
      EXPECT_NE(std::find(sent.begin(), sent.end(), *f), sent.end());
      ++good;
    }
    EXPECT_GT(good, 300u);
  }
  EXPECT_THROW(encode(Frame{1, 1, std::vector<std::uint8_t>(200, 0)}), suiboku::Error);
}
