#include "core/planning/bspline.hpp"

#include <gtest/gtest.h>

#include <numeric>

using namespace suiboku;

namespace {

BSpline2 sample_spline() {
  BSpline2 s;
  s.control = {{0, 0}, {1, 2}, {3, 3}, {4, 1}, {6, 0}, {7, 2}};
  return s;
}

}  // namespace

TEST(BSpline, ClampedEndsAndAPartitionOfUnity) {
  const BSpline2 s = sample_spline();
  EXPECT_TRUE(s.at(0.0).isApprox(s.control.front()));
  EXPECT_TRUE(s.at(1.0).isApprox(s.control.back()));
  const int m = static_cast<int>(s.control.size());
  for (double t = 0.0; t <= 1.0; t += 0.05) {
    const BasisAt b = cubic_basis(m, t);
    EXPECT_NEAR(std::accumulate(b.n.begin(), b.n.end(), 0.0), 1.0, 1e-12) << t;
    EXPECT_NEAR(std::accumulate(b.d1.begin(), b.d1.end(), 0.0), 0.0, 1e-9) << t;
    EXPECT_GE(b.first, 0);
    EXPECT_LE(b.first + 3, m - 1);
  }
  // The end tangent of a clamped cubic points at the second control point: C′(0) = 3(m−3)(P1−P0).
  EXPECT_TRUE(s.d1(0.0).isApprox(3.0 * (m - 3) * (s.control[1] - s.control[0])));
}

TEST(BSpline, DerivativesMatchFiniteDifferences) {
  const BSpline2 s = sample_spline();
  const double h = 1e-6;
  for (const double t : {0.1, 0.37, 0.5, 0.81}) {
    const Eigen::Vector2d fd1 = (s.at(t + h) - s.at(t - h)) / (2 * h);
    const Eigen::Vector2d fd2 = (s.d1(t + h) - s.d1(t - h)) / (2 * h);
    EXPECT_LT((s.d1(t) - fd1).norm(), 1e-5 * (1 + fd1.norm())) << t;
    EXPECT_LT((s.d2(t) - fd2).norm(), 1e-4 * (1 + fd2.norm())) << t;
    Eigen::Vector2d c, d1, d2;
    s.eval(t, c, d1, d2);
    EXPECT_TRUE(c.isApprox(s.at(t)));
    EXPECT_TRUE(d1.isApprox(s.d1(t)));
  }
}

TEST(BSpline, GramMatricesGiveTheSmoothnessIntegrals) {
  const BSpline2 s = sample_spline();
  const int m = static_cast<int>(s.control.size());
  Eigen::MatrixXd g1, g2;
  smoothness_gram(m, g1, g2);
  ASSERT_EQ(g1.rows(), m);
  EXPECT_TRUE(g1.isApprox(g1.transpose()));
  double e1 = 0.0, e2 = 0.0;  // Σ P_i·P_j G_ij
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const double dot =
          s.control[static_cast<std::size_t>(i)].dot(s.control[static_cast<std::size_t>(j)]);
      e1 += dot * g1(i, j);
      e2 += dot * g2(i, j);
    }
  // By another route: a fine midpoint rule over ‖C′‖² and ‖C″‖².
  double q1 = 0.0, q2 = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) / n;
    q1 += s.d1(t).squaredNorm() / n;
    q2 += s.d2(t).squaredNorm() / n;
  }
  EXPECT_NEAR(e1, q1, 1e-6 * q1);
  EXPECT_NEAR(e2, q2, 1e-4 * q2);  // C″ jumps at the knots: the midpoint rule is coarser there
}
