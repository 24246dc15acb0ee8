#include "core/strokes/side_by_side.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace suiboku;

namespace {

// A straight polyline from a to b with a point every pixel.
Polyline2D segment(Eigen::Vector2f a, Eigen::Vector2f b) {
  Polyline2D l;
  const int n = static_cast<int>(std::ceil((b - a).norm()));
  for (int i = 0; i <= n; ++i) l.points.push_back(a + (static_cast<float>(i) / n) * (b - a));
  return l;
}

constexpr float kMmPerPx = 0.2f;  // 1.5 mm = 7.5 px

}  // namespace

TEST(SideBySide, SamplesEveryPixelAlongTheLine) {
  const Polyline2D l{{{0, 0}, {10, 0}, {10, 5}}, false};
  const auto s = sample_polyline(l);
  EXPECT_EQ(s.size(), 16u);  // 15 px of length, both ends
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_LE((s[i] - s[i - 1]).norm(), 1.0f + 1e-4f);
  EXPECT_TRUE(s.back().isApprox(Eigen::Vector2f(10, 5)));
}

TEST(SideBySide, ParallelStrokesCloserThanTheDistanceArePaired) {
  const std::vector<Polyline2D> lines{segment({10, 10}, {200, 10}), segment({10, 15}, {200, 15}),
                                      segment({10, 40}, {200, 40})};
  // 5 px = 1 mm apart: side by side; 25 px = 5 mm further: not.
  const auto pairs = side_by_side_pairs(lines, kMmPerPx);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], std::make_pair(std::size_t{0}, std::size_t{1}));
}

TEST(SideBySide, AShortRunBesideALongStrokeCountsAgainstTheShorterOne) {
  // 30 px beside a 200 px stroke: 15 % of the long one, all of the short one.
  const std::vector<Polyline2D> lines{segment({0, 10}, {200, 10}), segment({50, 14}, {80, 14})};
  EXPECT_EQ(side_by_side_pairs(lines, kMmPerPx).size(), 1u);
  // A run over less than 20 % of the shorter stroke: a 100 px stroke that bends away after 15 px.
  Polyline2D bend = segment({50, 14}, {65, 14});
  const Polyline2D away = segment({65, 14}, {65, 100});
  bend.points.insert(bend.points.end(), away.points.begin() + 1, away.points.end());
  EXPECT_TRUE(side_by_side_pairs({lines[0], bend}, kMmPerPx).empty());
}

TEST(SideBySide, StrokesMeetingEndToEndOrAtATAreNotSideBySide) {
  // End to end at a shallow angle: the short stroke's first pixels lie near the other's end.
  const Polyline2D a = segment({0, 0}, {30, 0});
  const Polyline2D b = segment({30, 0}, {60, 4});
  EXPECT_TRUE(side_by_side_pairs({a, b}, kMmPerPx).empty());
  // A T: a stroke that ends on the body of another.
  const Polyline2D bar = segment({0, 50}, {100, 50});
  const Polyline2D stem = segment({50, 50}, {50, 80});
  EXPECT_TRUE(side_by_side_pairs({bar, stem}, kMmPerPx).empty());
}

TEST(SideBySide, TheRunIsMeasuredInSamplesOfTheCandidate) {
  SideBySideGrid grid(1.5f / kMmPerPx, 300, 300);
  grid.add(0, segment({10, 10}, {210, 10}));
  grid.add(2, segment({10, 100}, {210, 100}));
  EXPECT_EQ(grid.samples_of(0), 201u);
  EXPECT_EQ(grid.samples_of(1), 0u);  // never added
  const auto run = grid.run_beside(segment({60, 13}, {160, 13}));
  ASSERT_EQ(run.size(), 3u);
  // 101 samples, less those within 7.5 px of the candidate's own ends (8 at each end).
  EXPECT_NEAR(static_cast<double>(run[0]), 101.0 - 16.0, 2.0);
  EXPECT_EQ(run[2], 0u);
  EXPECT_TRUE(is_side_by_side(run[0], 101, grid.samples_of(0)));
  EXPECT_FALSE(is_side_by_side(15, 101, 201));
  EXPECT_THROW(SideBySideGrid(0.0f, 10, 10), std::exception);
}

TEST(SideBySide, EndRunsBesideMeasureTheRunsAtEitherEnd) {
  SideBySideGrid grid(5.0f, 400, 400);
  grid.add(0, Polyline2D{{{0, 100}, {300, 100}}});
  // 3 px under the stroke from x = 50 to 150, then down and away.
  const Polyline2D line{{{50, 103}, {150, 103}, {150, 300}}};
  const auto [lead, trail] = grid.end_runs_beside(line);
  EXPECT_NEAR(lead, 100.0f + 2.0f, 1.5f);  // along it, and 2 px more down until 5 px away
  EXPECT_EQ(trail, 0.0f);
  const Polyline2D beside_all{{{50, 103}, {250, 103}}};
  const auto [all_lead, all_trail] = grid.end_runs_beside(beside_all);
  EXPECT_FLOAT_EQ(all_lead, 200.0f);
  EXPECT_FLOAT_EQ(all_trail, 200.0f);
  // Near the stroke's own ends nothing counts as beside it (a line that continues it).
  const Polyline2D continuing{{{302, 100}, {390, 100}}};
  EXPECT_EQ(grid.end_runs_beside(continuing).first, 0.0f);
}
