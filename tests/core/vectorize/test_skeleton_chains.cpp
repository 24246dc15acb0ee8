#include "core/vectorize/skeleton_chains.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <set>

#include "core/base/error.hpp"
#include "core/vectorize/thinning.hpp"

using namespace suiboku;

namespace {

cv::Mat blank(int rows, int cols) {
  return cv::Mat(rows, cols, CV_8UC1, cv::Scalar(0));
}

bool adjacent(const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
  return a != b && (a - b).cwiseAbs().maxCoeff() == 1;
}

// Consecutive pixels 8-adjacent (and, for a loop, the last next to the first), no pixel twice.
void expect_connected_path(const PixelChain& c) {
  std::set<std::pair<int, int>> seen;
  for (std::size_t i = 0; i < c.pixels.size(); ++i) {
    EXPECT_TRUE(seen.insert({c.pixels[i].x(), c.pixels[i].y()}).second) << "pixel " << i;
    if (i > 0) {
      EXPECT_TRUE(adjacent(c.pixels[i - 1], c.pixels[i])) << "pixel " << i;
    }
  }
  if (c.closed) {
    EXPECT_TRUE(adjacent(c.pixels.back(), c.pixels.front()));
  }
}

}  // namespace

TEST(SkeletonChains, StaircasePixelsAreDroppedAndJunctionsSplit) {
  // An L-shaped staircase step (three mutually adjacent pixels) must not become a tiny loop.
  cv::Mat s = blank(20, 20);
  for (int x = 2; x <= 9; ++x) s.at<uchar>(5, x) = 255;
  s.at<uchar>(6, 9) = 255;  // the step: (9,5), (9,6), (10,6) are mutually adjacent
  for (int x = 10; x <= 17; ++x) s.at<uchar>(6, x) = 255;
  const auto chains = trace_skeleton(s);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_FALSE(chains[0].closed);
  EXPECT_EQ(chains[0].pixels.front(), Eigen::Vector2i(2, 5));
  EXPECT_EQ(chains[0].pixels.back(), Eigen::Vector2i(17, 6));
  // A plus sign: four arms from the junction at (15, 15) — its pixels, to the arm's free end.
  cv::Mat plus = blank(31, 31);
  for (int i = 2; i <= 28; ++i) plus.at<uchar>(15, i) = plus.at<uchar>(i, 15) = 255;
  const auto arms = trace_skeleton(plus);
  ASSERT_EQ(arms.size(), 4u);
  std::set<std::pair<int, int>> free_ends;
  for (const auto& c : arms) {
    const Eigen::Vector2i a = c.pixels.front(), b = c.pixels.back();
    const auto at_junction = [](const Eigen::Vector2i& p) {
      return (p - Eigen::Vector2i(15, 15)).cwiseAbs().maxCoeff() <= 1;
    };
    EXPECT_TRUE(at_junction(a) != at_junction(b));
    const Eigen::Vector2i end = at_junction(a) ? b : a;
    free_ends.insert({end.x(), end.y()});
    EXPECT_GE(c.pixels.size(), 13u);
  }
  EXPECT_EQ(free_ends, (std::set<std::pair<int, int>>{{2, 15}, {28, 15}, {15, 2}, {15, 28}}));
}

TEST(SkeletonChains, AnOpenLineIsOneChainFromEndToEnd) {
  cv::Mat s = blank(12, 24);
  for (int x = 2; x <= 17; ++x) s.at<uchar>(5, x) = 255;
  const auto chains = trace_skeleton(s);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_FALSE(chains[0].closed);
  ASSERT_EQ(chains[0].pixels.size(), 16u);
  // From one end to the other, x = column and y = row, in order.
  const bool forward = chains[0].pixels.front().x() == 2;
  for (int i = 0; i < 16; ++i)
    EXPECT_EQ(chains[0].pixels[static_cast<std::size_t>(i)],
              Eigen::Vector2i(forward ? 2 + i : 17 - i, 5));
  // Two lone neighbours are a chain of their own; nothing at all gives no chains.
  cv::Mat pair = blank(6, 6);
  pair.at<uchar>(2, 2) = pair.at<uchar>(3, 3) = 255;
  const auto two = trace_skeleton(pair);
  ASSERT_EQ(two.size(), 1u);
  EXPECT_EQ(two[0].pixels.size(), 2u);
  EXPECT_TRUE(trace_skeleton(blank(6, 6)).empty());
}

TEST(SkeletonChains, ARingIsOneClosedChainWithoutItsCornerPixels) {
  // The outline of columns 3–12, rows 3–10 has 2·10 + 2·8 − 4 = 32 pixels; each corner pixel
  // joins two neighbours that touch each other, so it is dropped: 28 remain, each listed once.
  cv::Mat s = blank(14, 16);
  cv::rectangle(s, cv::Point(3, 3), cv::Point(12, 10), 255, 1);
  ASSERT_EQ(cv::countNonZero(s), 32);
  const auto chains = trace_skeleton(s);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_TRUE(chains[0].closed);
  EXPECT_EQ(chains[0].pixels.size(), 28u);
  expect_connected_path(chains[0]);
  for (const Eigen::Vector2i& corner : {Eigen::Vector2i(3, 3), Eigen::Vector2i(12, 3),
                                        Eigen::Vector2i(12, 10), Eigen::Vector2i(3, 10)})
    EXPECT_EQ(std::count(chains[0].pixels.begin(), chains[0].pixels.end(), corner), 0);
}

TEST(SkeletonChains, ShortSpursArePrunedUnlessAskedNotTo) {
  // A line along row 10 with a three-pixel spur up from column 15.
  cv::Mat s = blank(20, 34);
  for (int x = 2; x <= 30; ++x) s.at<uchar>(10, x) = 255;
  for (int y = 7; y <= 9; ++y) s.at<uchar>(y, 15) = 255;
  const auto pruned = trace_skeleton(s);  // spur_length_px 6
  ASSERT_EQ(pruned.size(), 1u);
  std::set<std::pair<int, int>> ends{{pruned[0].pixels.front().x(), pruned[0].pixels.front().y()},
                                     {pruned[0].pixels.back().x(), pruned[0].pixels.back().y()}};
  EXPECT_EQ(ends, (std::set<std::pair<int, int>>{{2, 10}, {30, 10}}));
  for (const auto& p : pruned[0].pixels) EXPECT_GE(p.y(), 9);  // the spur's tip is gone
  expect_connected_path(pruned[0]);
  // Without pruning: two arms of the line and the spur, all from one junction.
  const auto kept = trace_skeleton(s, {.spur_length_px = 0});
  ASSERT_EQ(kept.size(), 3u);
  std::set<std::pair<int, int>> free_ends;
  for (const auto& c : kept) {
    expect_connected_path(c);
    free_ends.insert({c.pixels.front().x(), c.pixels.front().y()});
    free_ends.insert({c.pixels.back().x(), c.pixels.back().y()});
  }
  // Three free ends and the junction they share.
  EXPECT_EQ(free_ends.size(), 4u);
  EXPECT_TRUE(free_ends.count({2, 10}) && free_ends.count({30, 10}) && free_ends.count({15, 7}));
}

TEST(SkeletonChains, ChainsOfAThinnedDrawingAreConnectedPathsOnTheSkeleton) {
  cv::Mat ink = blank(200, 200);
  cv::circle(ink, {70, 80}, 45, 255, 4);
  cv::line(ink, {20, 170}, {180, 150}, 255, 3);
  cv::line(ink, {100, 160}, {150, 30}, 255, 3);  // a T on the first line
  const cv::Mat skeleton = thin_zhang_suen(ink);
  const auto chains = trace_skeleton(skeleton);
  // The ring, and the T cut at its junction into three arms; thinning leaves the junction a
  // small cluster, so a few-pixel link between its nodes may come too, and nothing else.
  int closed = 0, long_open = 0;
  for (const PixelChain& c : chains) {
    if (c.closed) {
      ++closed;
    } else if (c.pixels.size() >= 10) {
      ++long_open;
    } else {
      for (const auto& p : c.pixels)
        EXPECT_LT((p - Eigen::Vector2i(103, 157)).cast<float>().norm(), 5.0f);
    }
  }
  EXPECT_EQ(closed, 1);
  EXPECT_EQ(long_open, 3);
  for (const PixelChain& c : chains) {
    ASSERT_GE(c.pixels.size(), 2u);
    expect_connected_path(c);
    for (const auto& p : c.pixels) EXPECT_NE(skeleton.at<uchar>(p.y(), p.x()), 0);
  }
  EXPECT_THROW(trace_skeleton(cv::Mat(5, 5, CV_32FC1)), Error);
}
