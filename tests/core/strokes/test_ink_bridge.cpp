#include "core/strokes/ink_bridge.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/base/error.hpp"
#include "core/strokes/stroke_edits.hpp"

using namespace suiboku;

namespace {

// White paper with the lower half of a circle (centre (100, 100), radius 60) in 1 px black ink:
// its ends at (40, 100) and (160, 100), 120 px apart across blank paper, 188 px along the ink.
cv::Mat arc_image() {
  cv::Mat ink(200, 200, CV_8UC1, cv::Scalar(255));
  cv::ellipse(ink, {100, 100}, {60, 60}, 0, 0, 180, cv::Scalar(0), 1, cv::LINE_8);
  return ink;
}

// The distance from `p` to the nearest ink pixel, by brute force.
float distance_to_ink(const cv::Mat& ink, const Eigen::Vector2f& p) {
  float best = std::numeric_limits<float>::infinity();
  for (int y = 0; y < ink.rows; ++y)
    for (int x = 0; x < ink.cols; ++x)
      if (ink.at<std::uint8_t>(y, x) < 128)
        best = std::min(best,
                        (p - Eigen::Vector2f(static_cast<float>(x), static_cast<float>(y))).norm());
  return best;
}

float length(const std::vector<Eigen::Vector2f>& points) {
  float l = 0.0f;
  for (std::size_t k = 1; k < points.size(); ++k) l += (points[k] - points[k - 1]).norm();
  return l;
}

}  // namespace

TEST(InkBridge, FollowsACurvedArcWithinTwoPixelsOfInk) {
  const cv::Mat ink = arc_image();
  const auto path = ink_bridge(ink, {40, 100}, {160, 100});
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->front(), Eigen::Vector2f(40, 100));
  EXPECT_EQ(path->back(), Eigen::Vector2f(160, 100));
  for (const auto& p : *path) EXPECT_LE(distance_to_ink(ink, p), 2.0f) << p.transpose();
  // Along the half circle (π·60 ≈ 188 px), not the 120 px chord.
  EXPECT_GT(length(*path), 175.0f);
  EXPECT_LT(length(*path), 215.0f);
  for (std::size_t k = 1; k < path->size(); ++k)
    EXPECT_LE(((*path)[k] - (*path)[k - 1]).norm(), 1.5f);
}

TEST(InkBridge, AGapOverBlankPaperHasNoPath) {
  cv::Mat ink(100, 200, CV_8UC1, cv::Scalar(255));
  cv::line(ink, {10, 50}, {80, 50}, cv::Scalar(0));
  cv::line(ink, {110, 50}, {190, 50}, cv::Scalar(0));  // 30 px of paper between them
  EXPECT_FALSE(ink_bridge(ink, {80, 50}, {110, 50}).has_value());
  // Within reach: a 4 px gap is bridged (2 px from either side).
  cv::line(ink, {84, 50}, {106, 50}, cv::Scalar(0));
  EXPECT_TRUE(ink_bridge(ink, {80, 50}, {110, 50}).has_value());
}

TEST(InkBridge, AnEndOffTheInkOrALimitGivesNothing) {
  const cv::Mat ink = arc_image();
  EXPECT_FALSE(ink_bridge(ink, {100, 100}, {160, 100}).has_value());  // the centre: paper
  EXPECT_FALSE(ink_bridge(ink, {-5, 100}, {160, 100}).has_value());   // off the image
  InkBridgeOptions limited;
  limited.max_length_px = 150.0f;
  EXPECT_FALSE(ink_bridge(ink, {40, 100}, {160, 100}, limited).has_value());
  // A gap within reach is bridged straight, even on paper.
  cv::Mat paper(20, 20, CV_8UC1, cv::Scalar(255));
  EXPECT_EQ(ink_bridge(paper, {5, 5}, {6.5f, 5}).value().size(), 2u);
  EXPECT_FALSE(ink_bridge(paper, {5, 5}, {9, 5}).has_value());
  EXPECT_THROW(ink_bridge(cv::Mat(), {0, 0}, {1, 1}), Error);
  EXPECT_THROW(ink_bridge(cv::Mat(10, 10, CV_32FC1), {0, 0}, {1, 1}), Error);
}

TEST(InkBridge, MergeAlongThePathStaysOnTheArc) {
  // Two strokes on the arc's ends (left one upward, right one downward) joined along the arc.
  const cv::Mat ink = arc_image();
  StrokeSet set;
  Stroke a, b;
  a.id = 1;
  a.shape.points = {{40, 60}, {40, 100}};
  b.id = 2;
  b.shape.points = {{160, 100}, {160, 60}};
  set.strokes = {a, b};
  set.next_id = 3;
  const auto [from, to] = merge_ends(set, 1, 2);
  EXPECT_EQ(from, Eigen::Vector2f(40, 100));
  EXPECT_EQ(to, Eigen::Vector2f(160, 100));
  const auto path = ink_bridge(ink, from, to);
  ASSERT_TRUE(path.has_value());
  StrokeSet merged = set;
  apply(merged, edit_merge(set, 1, 2, *path));
  ASSERT_EQ(merged.strokes.size(), 1u);
  const auto& points = merged.strokes[0].shape.points;
  EXPECT_EQ(points.front(), Eigen::Vector2f(40, 60));
  EXPECT_EQ(points.back(), Eigen::Vector2f(160, 60));
  // The bridge (all but the strokes' own 40 px segments) has points at most a pixel apart.
  for (std::size_t k = 2; k + 1 < points.size(); ++k)
    EXPECT_LE((points[k] - points[k - 1]).norm(), 1.0001f) << k;
  for (const auto& p : points)
    if (p.y() > 100.5f) {
      EXPECT_LE(distance_to_ink(ink, p), 2.0f) << p.transpose();
    }
  EXPECT_GT(length(points), 80.0f + 175.0f);
}
