#include "core/vectorize/corners.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace suiboku;

namespace {

std::vector<Eigen::Vector2f> circle(float r, int n) {
  std::vector<Eigen::Vector2f> p;
  for (int i = 0; i < n; ++i) {
    const float a = 2.0f * static_cast<float>(M_PI) * static_cast<float>(i) / static_cast<float>(n);
    p.emplace_back(500.0f + r * std::cos(a), 400.0f + r * std::sin(a));
  }
  return p;
}

}  // namespace

TEST(Corners, CurvatureOfACircleIsOneOverItsRadius) {
  for (const float r : {30.0f, 80.0f, 250.0f}) {
    const auto p = circle(r, static_cast<int>(2.0f * static_cast<float>(M_PI) * r));
    const Eigen::VectorXf k = chain_curvature(p, true, corner_scale(static_cast<int>(p.size())));
    EXPECT_NEAR(k.cwiseAbs().mean(), 1.0f / r, 0.02f / r) << r;
    EXPECT_LT(k.cwiseAbs().maxCoeff() - k.cwiseAbs().minCoeff(), 0.05f / r) << r;
  }
  // A straight open chain far from the origin has none (large coordinates cost no precision).
  std::vector<Eigen::Vector2f> line;
  for (int i = 0; i < 300; ++i) line.emplace_back(9000.0f + static_cast<float>(i), 7000.0f);
  EXPECT_LT(chain_curvature(line, false, 3.0f).cwiseAbs().maxCoeff(), 1e-4f);
}

TEST(Corners, CandidatesOfAnLShapeAndTheRoleOfMu) {
  // An open L: 150 points right, then 150 down — one corner at index 150.
  std::vector<Eigen::Vector2f> l;
  for (int i = 0; i <= 150; ++i) l.emplace_back(static_cast<float>(i), 0.0f);
  for (int i = 1; i <= 150; ++i) l.emplace_back(150.0f, static_cast<float>(i));
  const auto cands = corner_candidates(l, false);
  ASSERT_EQ(cands.size(), 1u);
  EXPECT_NEAR(cands[0].index, 150, 2);
  EXPECT_NEAR(cands[0].angle_deg, 90.0f, 3.0f);
  // The region of support spans both straight arms, so its mean |κ| is far below the peak.
  EXPECT_GT(cands[0].abs_curvature, 10.0f * cands[0].support_mean);
  EXPECT_EQ(select_corners(cands, 160.0f), std::vector<int>{cands[0].index});
  // μ/100 above the peak-to-mean ratio makes it a round corner.
  const float ratio = cands[0].abs_curvature / cands[0].support_mean;
  EXPECT_TRUE(select_corners(cands, 100.0f * ratio * 1.01f).empty());
  // A 170° bend is a false corner (wider than 160°).
  std::vector<Eigen::Vector2f> bend;
  for (int i = 0; i <= 150; ++i) bend.emplace_back(static_cast<float>(i), 0.0f);
  const float a = 10.0f * static_cast<float>(M_PI) / 180.0f;
  for (int i = 1; i <= 150; ++i)
    bend.emplace_back(150.0f + static_cast<float>(i) * std::cos(a),
                      static_cast<float>(i) * std::sin(a));
  EXPECT_TRUE(corner_candidates(bend, false).empty());
}
