#include "core/planning/stroke_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace suiboku;

TEST(StrokeOrder, TravelOrderCutsPenUpTravelByFortyPercentOnRandomSets) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(0.0, 200.0), ang(0.0, 6.283185), len(5.0, 40.0);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<StrokeEnds> strokes;
    for (int i = 0; i < 60; ++i) {
      const Eigen::Vector2d a(pos(rng), pos(rng));
      const double t = ang(rng), l = len(rng);
      strokes.push_back({a, a + l * Eigen::Vector2d(std::cos(t), std::sin(t))});
    }
    const Eigen::Vector2d home(100.0, -20.0);
    const double artist = travel_length(strokes, artist_order(strokes.size()), home);
    for (const bool keep : {false, true}) {
      const auto order = travel_order(strokes, home, keep);
      // A permutation, every stroke once; kept directions are kept.
      std::vector<int> seen(strokes.size(), 0);
      for (const auto& o : order) {
        ++seen[o.index];
        if (keep) {
          EXPECT_FALSE(o.reversed);
        }
      }
      for (const int c : seen) EXPECT_EQ(c, 1);
      const double travel = travel_length(strokes, order, home);
      EXPECT_LT(travel, 0.6 * artist) << "trial " << trial << " keep " << keep;
    }
  }
}

TEST(StrokeOrder, ArtistOrderIsAsEditedAndTravelCountsFromHome) {
  const auto order = artist_order(3);
  ASSERT_EQ(order.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(order[k].index, k);
    EXPECT_FALSE(order[k].reversed);
  }
  const std::vector<StrokeEnds> s{{{0, 0}, {10, 0}}, {{10, 5}, {0, 5}}};
  // home (0, -3) → (0, 0): 3; (10, 0) → (10, 5): 5.
  EXPECT_DOUBLE_EQ(travel_length(s, artist_order(2), {0, -3}), 8.0);
  // Reversing the second stroke: (10, 0) → (0, 5) instead.
  EXPECT_DOUBLE_EQ(travel_length(s, {{0, false}, {1, true}}, {0, -3}), 3.0 + std::sqrt(125.0));
  EXPECT_TRUE(travel_order({}, {0, 0}, false).empty());
}
