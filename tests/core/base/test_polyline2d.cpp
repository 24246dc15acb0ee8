#include "core/base/polyline2d.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace suiboku;

TEST(Polyline2D, LengthCountsTheClosingSegmentOfALoop) {
  Polyline2D square{{{0, 0}, {3, 0}, {3, 4}, {0, 4}}, false};
  EXPECT_FLOAT_EQ(polyline_length(square), 3 + 4 + 3);
  square.closed = true;
  EXPECT_FLOAT_EQ(polyline_length(square), 3 + 4 + 3 + 4);
  EXPECT_FLOAT_EQ(polyline_length(Polyline2D{{{1, 1}}, false}), 0.0f);
  EXPECT_FLOAT_EQ(polyline_length(Polyline2D{}), 0.0f);
  // A diagonal: Pythagoras by hand.
  EXPECT_NEAR(polyline_length(Polyline2D{{{0, 0}, {1, 1}, {2, 2}}, false}), 2.0f * std::sqrt(2.0f),
              1e-6f);
}

TEST(Polyline2D, SnapsToTheNearestPointWithinTolerance) {
  const std::vector<Polyline2D> lines{{{{0, 0}, {10, 0}}, false}, {{{10, 1}, {20, 5}}, false}};
  EXPECT_EQ(snap_to_points(lines, {9.6f, 0.7f}, 2.0f), Eigen::Vector2f(10, 1));  // 0.5 vs 0.78
  EXPECT_EQ(snap_to_points(lines, {0.5f, 0.5f}, 1.0f), Eigen::Vector2f(0, 0));
  const Eigen::Vector2f far(5.0f, 5.0f);
  EXPECT_EQ(snap_to_points(lines, far, 2.0f), far);  // nothing near: the point itself
  EXPECT_EQ(snap_to_points({}, far, 100.0f), far);
}

TEST(Polyline2D, EqualityComparesPointsAndClosure) {
  const Polyline2D a{{{0, 0}, {1, 2}}, false};
  Polyline2D b = a;
  EXPECT_EQ(a, b);
  b.closed = true;
  EXPECT_FALSE(a == b);
  b = a;
  b.points[1].y() = 2.5f;
  EXPECT_FALSE(a == b);
}

TEST(Polyline2D, DistanceToAPathIsToItsNearestSegment) {
  const std::vector<Eigen::Vector2d> path{{0, 0}, {10, 0}, {10, 10}};
  EXPECT_DOUBLE_EQ(distance_to_path({5, 3}, path), 3.0);      // over the first segment
  EXPECT_DOUBLE_EQ(distance_to_path({13, 4}, path), 3.0);     // beside the second
  EXPECT_DOUBLE_EQ(distance_to_path({-3, -4}, path), 5.0);    // past the first end
  EXPECT_DOUBLE_EQ(distance_to_path({1, 1}, {{4, 5}}), 5.0);  // one point
  EXPECT_TRUE(std::isinf(distance_to_path({1, 1}, {})));
}

TEST(Polyline2D, SubPolylineCutsByArcLength) {
  const Polyline2D line{{{0, 0}, {4, 0}, {4, 6}}};  // 4 px right, then 6 px down
  const Polyline2D mid = sub_polyline(line, 2.0f, 7.0f);
  ASSERT_EQ(mid.points.size(), 3u);
  EXPECT_TRUE(mid.points[0].isApprox(Eigen::Vector2f(2, 0)));
  EXPECT_TRUE(mid.points[1].isApprox(Eigen::Vector2f(4, 0)));
  EXPECT_TRUE(mid.points[2].isApprox(Eigen::Vector2f(4, 3)));
  EXPECT_NEAR(polyline_length(mid), 5.0f, 1e-5f);
  EXPECT_EQ(sub_polyline(line, -1.0f, 100.0f).points, line.points);  // clamped to the line
  const Polyline2D tail = sub_polyline(line, 5.0f, 10.0f);
  EXPECT_TRUE(tail.points.front().isApprox(Eigen::Vector2f(4, 1)));
  EXPECT_TRUE(tail.points.back().isApprox(Eigen::Vector2f(4, 6)));
}
