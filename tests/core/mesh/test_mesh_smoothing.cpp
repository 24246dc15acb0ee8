#include "core/mesh/mesh_smoothing.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tests/support/shapes.hpp"

using namespace suiboku;

namespace {

double mean_radius(const Mesh& m) {
  double r = 0.0;
  for (int v = 0; v < m.num_vertices(); ++v) r += m.V.row(v).cast<double>().norm();
  return r / m.num_vertices();
}

double radius_spread(const Mesh& m) {
  const double mean = mean_radius(m);
  double s = 0.0;
  for (int v = 0; v < m.num_vertices(); ++v) s += std::abs(m.V.row(v).cast<double>().norm() - mean);
  return s / m.num_vertices();
}

}  // namespace

TEST(MeshSmoothing, TaubinRemovesNoiseWithoutShrinking) {
  Mesh sphere = test::make_icosphere(3, 1.0f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> bump(-0.03f, 0.03f);
  RowMatrixX3f v = sphere.V;
  for (int i = 0; i < v.rows(); ++i) v.row(i) *= 1.0f + bump(rng);
  const Mesh noisy = build_mesh(v, sphere.F, "noisy sphere");
  const Mesh smooth = smooth_mesh(noisy);
  EXPECT_EQ(smooth.num_faces(), noisy.num_faces());  // the same surface, its vertices moved
  EXPECT_EQ(smooth.num_vertices(), noisy.num_vertices());
  EXPECT_LT(radius_spread(smooth), 0.5 * radius_spread(noisy));
  EXPECT_NEAR(mean_radius(smooth), mean_radius(noisy), 0.02);  // λ|μ: no shrinkage
  // Plain Laplacian steps (μ = 0) shrink it, which is why Taubin's inflating step is there.
  SmoothingOptions laplacian;
  laplacian.mu = 0.0f;
  laplacian.iterations = 40;
  EXPECT_LT(mean_radius(smooth_mesh(noisy, laplacian)), mean_radius(smooth) - 0.02);
}
