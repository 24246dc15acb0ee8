#include "core/strokes/stroke_picking.hpp"

#include <gtest/gtest.h>

using namespace suiboku;

namespace {

Stroke line(std::uint64_t id, Eigen::Vector2f a, Eigen::Vector2f b, bool picked) {
  Stroke s;
  s.id = id;
  s.shape.points = {a, b};
  s.picked = picked;
  return s;
}

}  // namespace

// A long unpicked line along y = 100, a 6 px speck just beside it, a picked line crossing both.
class StrokePicking : public ::testing::Test {
 protected:
  StrokeSet set;
  void SetUp() override {
    set.strokes = {line(1, {0, 100}, {300, 100}, false), line(2, {150, 104}, {156, 104}, false),
                   line(3, {200, 0}, {200, 300}, true)};
    set.next_id = 4;
  }
};

TEST_F(StrokePicking, DistanceToASegmentAndALoop) {
  EXPECT_FLOAT_EQ(distance_to_stroke(set.strokes[0].shape, {50, 104}), 4.0f);
  EXPECT_FLOAT_EQ(distance_to_stroke(set.strokes[0].shape, {-3, 96}), 5.0f);
  Polyline2D loop{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, true};
  EXPECT_FLOAT_EQ(distance_to_stroke(loop, {-2, 5}), 2.0f);  // the closing segment counts
  loop.closed = false;
  EXPECT_GT(distance_to_stroke(loop, {-2, 5}), 2.0f);
}

TEST_F(StrokePicking, ALongStrokeOverASpeckEvenWhenTheSpeckIsNearer) {
  // The speck 1.5 px away, the long line 2.5 px (tolerance 6, head start 3): the line.
  EXPECT_EQ(preferred_hit(set, {153, 102.5f}, 6), std::optional<std::uint64_t>(1));
  // On the speck, the line 4 px away: the speck is plainly nearer.
  EXPECT_EQ(preferred_hit(set, {153, 104}, 6), std::optional<std::uint64_t>(2));
  // Nothing but the speck within tolerance: the speck.
  set.strokes[0].shape.points = {{0, 120}, {300, 120}};
  EXPECT_EQ(preferred_hit(set, {153, 102.5f}, 6), std::optional<std::uint64_t>(2));
}

TEST_F(StrokePicking, APickedStrokeOverAnUnpickedOne) {
  // Near the crossing the picked vertical line wins over the nearer unpicked horizontal one…
  EXPECT_EQ(preferred_hit(set, {198.5f, 100}, 4), std::optional<std::uint64_t>(3));
  // … unless that one is plainly nearer (3 px against 0).
  EXPECT_EQ(preferred_hit(set, {197, 100}, 4), std::optional<std::uint64_t>(1));
  set.strokes[2].picked = false;
  EXPECT_EQ(preferred_hit(set, {198.5f, 100}, 4), std::optional<std::uint64_t>(1));
}

TEST_F(StrokePicking, TheNearestAmongEqualsAndNothingOutsideTheTolerance) {
  set.strokes.push_back(line(4, {0, 106}, {300, 106}, false));
  EXPECT_EQ(preferred_hit(set, {50, 104.5f}, 4), std::optional<std::uint64_t>(4));
  EXPECT_EQ(preferred_hit(set, {50, 101}, 4), std::optional<std::uint64_t>(1));
  EXPECT_FALSE(preferred_hit(set, {50, 50}, 4).has_value());
  EXPECT_FALSE(preferred_hit(StrokeSet{}, {50, 100}, 4).has_value());
}
