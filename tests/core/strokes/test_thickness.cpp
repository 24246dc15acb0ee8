#include "core/strokes/thickness.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace suiboku;

TEST(Thickness, FollowsEquation3) {
  const Thickness t{4.0f, 25.0f};
  const int n = 40;
  const std::vector<float> w = stroke_thickness(n, t);
  ASSERT_EQ(w.size(), 40u);
  // The formula evaluated by hand at a few samples (i is 1-based).
  const auto eq3 = [&](int i) {
    const double u = i < n / 2.0 ? 2.0 * i / n : 2.0 * (n - i) / n;
    return (1 - std::pow(u, 0.6)) * 4.0 + std::pow(u, 0.6) * 25.0;
  };
  for (int i : {1, 5, 10, 19, 20, 21, 30, 40}) EXPECT_NEAR(w[i - 1], eq3(i), 1e-4) << i;
  EXPECT_FLOAT_EQ(w[19], 25.0f);  // i = n/2: the widest point
  EXPECT_FLOAT_EQ(w[39], 4.0f);   // i = n: t_min at the end
  // Swells to the middle, then thins.
  for (int i = 1; i < 20; ++i) EXPECT_GT(w[i], w[i - 1]);
  for (int i = 20; i < 40; ++i) EXPECT_LT(w[i], w[i - 1]);
  // γ < 1 swells fast: a quarter of the way along it is already past the mean of the range.
  EXPECT_GT(w[9], 0.5f * (4.0f + 25.0f));
  EXPECT_TRUE(stroke_thickness(0, t).empty());
}
