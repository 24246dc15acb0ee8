#include "core/ink/ink_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace suiboku;

TEST(InkModel, NoutanDegreeIsEquation5) {
  const InkOptions o;
  for (const float lambda : {1.0f / 12, 4.0f / 12, 7.0f / 12})
    for (const float t : {0.5f, 1.5f, 3.0f})
      EXPECT_NEAR(noutan_degree(lambda, t, o), lambda * (1.0f - std::exp(-o.c1 * t)), 1e-6f);
  EXPECT_FLOAT_EQ(max_noutan_degree(o), noutan_degree(7.0f / 12, 3.0f, o));
}

TEST(InkModel, KasureDegreeIsTheRunningSumOfEquation6) {
  // A straight stroke of 11 samples 2 mm apart, 4 mm wide: each segment paints 8 mm².
  std::vector<Eigen::Vector2f> c;
  std::vector<float> w(11, 4.0f);
  for (int i = 0; i <= 10; ++i) c.emplace_back(2.0f * i, 0.0f);
  const InkOptions o;
  const float lambda = 0.25f, t = 1.0f;
  const std::vector<float> d = kasure_degree(c, w, lambda, t, o);
  ASSERT_EQ(d.size(), 11u);
  const float taken = 2.0f * lambda * (1.0f - std::exp(-o.c3 * t));
  for (int i = 0; i <= 10; ++i)
    EXPECT_NEAR(d[static_cast<std::size_t>(i)], o.c2 * (8.0f * 2.0f * i) / taken, 1e-6f) << i;
  // More ink taken up (a deeper dip) runs dry later.
  EXPECT_LT(kasure_degree(c, w, 0.5f, t, o).back(), d.back());
}

TEST(InkModel, NoutanTonesDarkenWithLambdaAndDipTime) {
  std::vector<Eigen::Vector2f> c{{0, 0}, {10, 0}, {20, 0}};
  const std::vector<float> w(3, 3.0f);
  const auto tone = [&](float lambda, float t) {
    return stroke_tone(c, w, {InkStyle::NoutanThick, lambda, t})[1];
  };
  EXPECT_LT(tone(1.0f / 12, 1.5f), tone(7.0f / 12, 1.5f));
  EXPECT_LT(tone(4.0f / 12, 0.5f), tone(4.0f / 12, 3.0f));
  for (const float v : stroke_tone(c, w, {InkStyle::NoutanGradient, 4.0f / 12, 1.5f})) {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
}

TEST(InkModel, BristleThresholdsAreSeededWithinTheirRange) {
  const InkOptions o;
  const std::vector<float> a = bristle_thresholds(5, o);
  ASSERT_EQ(a.size(), static_cast<std::size_t>(o.bristles));
  for (const float v : a) {
    EXPECT_GE(v, o.dry_onset);
    EXPECT_LT(v, 1.0f + o.dry_onset);
  }
  EXPECT_EQ(a, bristle_thresholds(5, o));
  EXPECT_NE(a, bristle_thresholds(6, o));
}
