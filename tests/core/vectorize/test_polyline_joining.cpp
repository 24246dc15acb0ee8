#include "core/vectorize/polyline_joining.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace suiboku;

namespace {

// Points one pixel apart on a circle of radius r from angle a0 to a1 (radians).
Polyline2D arc(float r, float a0, float a1) {
  Polyline2D l;
  const int n = static_cast<int>(std::ceil(r * std::abs(a1 - a0)));
  for (int i = 0; i <= n; ++i) {
    const float a = a0 + (a1 - a0) * static_cast<float>(i) / static_cast<float>(n);
    l.points.emplace_back(200.0f + r * std::cos(a), 200.0f + r * std::sin(a));
  }
  return l;
}

Polyline2D segment(Eigen::Vector2f a, Eigen::Vector2f b) {
  Polyline2D l;
  const int n = static_cast<int>(std::ceil((b - a).norm()));
  for (int i = 0; i <= n; ++i) l.points.push_back(a + (static_cast<float>(i) / n) * (b - a));
  return l;
}

constexpr float kPi = std::numbers::pi_v<float>;

}  // namespace

TEST(PolylineJoining, ACircleBrokenWithGapsBecomesOneLoop) {
  // Four arcs, shuffled and reversed, with gaps of about 6 px between them.
  const float gap = 6.0f / 100.0f;
  std::vector<Polyline2D> pieces{arc(100, 0.5f * kPi + gap, kPi), arc(100, 0, 0.5f * kPi),
                                 arc(100, 1.5f * kPi + gap, 2.0f * kPi - gap),
                                 arc(100, kPi + gap, 1.5f * kPi)};
  std::reverse(pieces[2].points.begin(), pieces[2].points.end());
  std::vector<std::vector<int>> sources;
  const std::vector<Polyline2D> joined = join_polylines(pieces, {}, &sources);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_TRUE(joined[0].closed);
  EXPECT_EQ(sources[0].size(), 4u);
  EXPECT_NEAR(polyline_length(joined[0]), 2.0f * kPi * 100.0f, 8.0f);
  // The gaps are bridged with points at most a pixel apart.
  for (std::size_t i = 1; i < joined[0].points.size(); ++i)
    EXPECT_LE((joined[0].points[i] - joined[0].points[i - 1]).norm(), 1.05f);
}

TEST(PolylineJoining, ASharpCornerAndAWideGapStaySplit) {
  // An L: the brush lifts at the corner.
  const std::vector<Polyline2D> corner{segment({0, 0}, {100, 0}), segment({100, 0}, {100, 100})};
  EXPECT_EQ(join_polylines(corner).size(), 2u);
  JoinOptions wide;
  wide.max_turn_deg = 100.0f;  // unless the turn allowed is wider
  EXPECT_EQ(join_polylines(corner, wide).size(), 1u);
  // In line, but 30 px apart.
  EXPECT_EQ(join_polylines({segment({0, 0}, {100, 0}), segment({130, 0}, {230, 0})}).size(), 2u);
  // In line but offset sideways: the gap turns away from both tangents.
  EXPECT_EQ(join_polylines({segment({0, 0}, {100, 0}), segment({104, 8}, {204, 8})}).size(), 2u);
}

TEST(PolylineJoining, AtATheStraightPairJoinsAndTheStemStays) {
  const std::vector<Polyline2D> t{segment({0, 50}, {100, 50}), segment({100, 50}, {100, 150}),
                                  segment({200, 50}, {100, 50})};
  std::vector<std::vector<int>> sources;
  const std::vector<Polyline2D> joined = join_polylines(t, {}, &sources);
  ASSERT_EQ(joined.size(), 2u);
  EXPECT_EQ(sources[0], (std::vector<int>{0, 2}));
  EXPECT_NEAR(polyline_length(joined[0]), 200.0f, 1e-3);
  EXPECT_EQ(sources[1], (std::vector<int>{1}));
}

TEST(PolylineJoining, ClosedLinesAndAShortHookAreKept) {
  Polyline2D loop = arc(50, 0, 2.0f * kPi);
  loop.points.pop_back();
  loop.closed = true;
  // A hook whose ends nearly meet but that is too short to be a loop.
  const Polyline2D hook = arc(5, 0.3f, 2.0f * kPi - 0.3f);
  const std::vector<Polyline2D> out = join_polylines({loop, hook});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1], loop);
  EXPECT_FALSE(out[0].closed);
  // An open circle whose ends meet closes.
  const std::vector<Polyline2D> circle = join_polylines({arc(60, 0.05f, 2.0f * kPi - 0.05f)});
  ASSERT_EQ(circle.size(), 1u);
  EXPECT_TRUE(circle[0].closed);
}
