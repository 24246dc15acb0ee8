#include "core/lines/line_chaining.hpp"

#include <gtest/gtest.h>

using namespace suiboku;

namespace {
LineSegment seg(float x0, float y0, float x1, float y1, int k0, int k1) {
  LineSegment s;
  s.p[0] = {x0, y0, 0};
  s.p[1] = {x1, y1, 0};
  s.key[0] = k0;
  s.key[1] = k1;
  return s;
}
}  // namespace

TEST(LineChaining, JoinsSegmentsInAnyOrientationIntoOnePath) {
  // A path 0-1-2-3 with the middle segment reversed and the segments shuffled.
  const std::vector<LineSegment> s = {seg(2, 0, 3, 0, 2, 3), seg(0, 0, 1, 0, 0, 1),
                                      seg(2, 0, 1, 0, 2, 1)};
  std::vector<int> ws;
  std::vector<Polyline> out;
  chain_segments(s, LineType::Contour, 4, ws, out);
  ASSERT_EQ(out.size(), 1u);
  ASSERT_EQ(out[0].points.size(), 4u);
  EXPECT_FALSE(out[0].closed);
  const float first = out[0].points.front().x(), last = out[0].points.back().x();
  EXPECT_EQ(std::min(first, last), 0.0f);
  EXPECT_EQ(std::max(first, last), 3.0f);
  for (int k : ws) EXPECT_EQ(k, -1);  // workspace left clean
}

TEST(LineChaining, LoopsComeOutClosed) {
  const std::vector<LineSegment> s = {seg(0, 0, 1, 0, 0, 1), seg(1, 0, 1, 1, 1, 2),
                                      seg(1, 1, 0, 1, 2, 3), seg(0, 1, 0, 0, 3, 0)};
  std::vector<int> ws;
  std::vector<Polyline> out;
  chain_segments(s, LineType::Contour, 4, ws, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].closed);
  EXPECT_EQ(out[0].points.size(), 4u);
}

TEST(LineChaining, JunctionsAndFreeEndsStopChains) {
  // Three segments meeting at key 9 (a Y), plus one with free ends.
  const std::vector<LineSegment> s = {seg(0, 0, 1, 1, 0, 9), seg(2, 0, 1, 1, 1, 9),
                                      seg(1, 2, 1, 1, 2, 9), seg(5, 5, 6, 6, -1, -1)};
  std::vector<int> ws;
  std::vector<Polyline> out;
  chain_segments(s, LineType::Crease, 10, ws, out);
  EXPECT_EQ(out.size(), 4u);
  for (const auto& p : out) EXPECT_EQ(p.points.size(), 2u);
}
