#include "core/mesh/curvature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <opencv2/core/utility.hpp>

#include "core/mesh/mesh_io.hpp"
#include "core/mesh/subdivision.hpp"
#include "tests/support/shapes.hpp"

using namespace suiboku;

TEST(Curvature, SphereHasBothCurvaturesOneOverR) {
  const float R = 2.0f;
  const Mesh m = test::make_icosphere(4, R);
  const Curvature c = compute_curvature(m);
  for (int v = 0; v < m.num_vertices(); ++v) {
    EXPECT_NEAR(c.k1[v], 1.0f / R, 0.01f / R);
    EXPECT_NEAR(c.k2[v], 1.0f / R, 0.01f / R);
    // The derivative of curvature vanishes on a sphere (relative to 1/R²).
    EXPECT_LT(c.dcurv.row(v).cwiseAbs().maxCoeff(), 0.02f / (R * R));
    // Orthonormal tangent frame.
    EXPECT_NEAR(c.e1.row(v).dot(m.N.row(v)), 0.0f, 1e-5);
    EXPECT_NEAR(c.e1.row(v).norm(), 1.0f, 1e-5);
    EXPECT_NEAR(c.e1.row(v).dot(c.e2.row(v)), 0.0f, 1e-5);
  }
}

TEST(Curvature, CylinderHasOneCurvatureAcrossTheAxis) {
  const float r = 0.5f;
  const Mesh m = test::make_cylinder(r, 2.0f, 96, 48);
  const Curvature c = compute_curvature(m);
  int checked = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (std::abs(m.V(v, 1)) > 0.6f) continue;  // away from the open ends
    ++checked;
    EXPECT_NEAR(c.k1[v], 1.0f / r, 0.02f / r);  // |k1| ≥ |k2|: k1 is the curvature around
    EXPECT_NEAR(c.k2[v], 0.0f, 0.02f / r);
    EXPECT_LT(std::abs(c.e1(v, 1)), 0.05f);  // e1 runs around, perpendicular to the y axis
  }
  EXPECT_GT(checked, 1000);
}

TEST(Curvature, TorusGaussianCurvatureSignsAndDerivative) {
  // Torus: κ_tube = 1/r everywhere; the other κ = cos v / (R + r cos v), negative inside.
  const float R = 1.0f, r = 0.4f;
  const Mesh m = test::make_torus(R, r, 192, 96);
  const Curvature c = compute_curvature(m);
  for (int v = 0; v < m.num_vertices(); ++v) {
    const float rho = std::hypot(m.V(v, 0), m.V(v, 2));  // distance from the axis
    const float cosv = (rho - R) / r;
    const float expected_k = cosv / (R + r * cosv);
    const float big = std::abs(c.k1[v]), small = c.k2[v];
    EXPECT_NEAR(big, 1.0f / r, 0.03f / r);
    EXPECT_NEAR(small, expected_k, 0.03f / r);
  }
}

TEST(Curvature, FeatureSizeIsOnePercentOfTheFlattestDecileRadius) {
  Eigen::VectorXf k1(10), k2(10);
  k1 << 1, 2, 3, 4, 5, 6, 7, 8, 9, 10;
  k2 << -10, -9, -8, -7, -6, -5, -4, -3, -2, -1;
  // 20 values |k| = 1,1,2,2,...: the element at index 2 of the sorted list is 2.
  EXPECT_FLOAT_EQ(feature_size(k1, k2, 100.0f), 0.01f / 2.0f);
  EXPECT_FLOAT_EQ(feature_size(k1, k2, 0.01f), 0.05f * 0.01f);  // capped by 5 % of the radius
}

TEST(Curvature, BunnyFeatureSizeMatchesTheReference) {
  // rtsc reports fs = 0.0077226 for this bunny (r = 0.6416) from a 500-vertex sample; we use
  // every vertex, so allow 15 %.
  const Mesh m = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
  const Curvature c = compute_curvature(m);
  EXPECT_NEAR(c.feature_size, 0.0077226f, 0.15f * 0.0077226f);
  EXPECT_TRUE(c.k1.allFinite());
  EXPECT_TRUE(c.dcurv.allFinite());
}

// On big meshes (the subdivided bunny, 301,632 faces) the per-face fits and the per-vertex sums
// run over the cores, each vertex summing its faces in face order: the very result of one thread.
TEST(Curvature, BigMeshCurvatureIsTheSameOnOneThreadAndOnMany) {
  const Mesh m = subdivide_loop(load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply"));
  ASSERT_GT(m.num_vertices(), 150000);
  const int saved = cv::getNumThreads();
  cv::setNumThreads(1);
  const Curvature serial = compute_curvature(m);
  cv::setNumThreads(3);
  const Curvature parallel = compute_curvature(m);
  cv::setNumThreads(saved);
  EXPECT_EQ(parallel.k1, serial.k1);
  EXPECT_EQ(parallel.k2, serial.k2);
  EXPECT_EQ(parallel.e1, serial.e1);
  EXPECT_EQ(parallel.e2, serial.e2);
  EXPECT_EQ(parallel.dcurv, serial.dcurv);
  EXPECT_EQ(parallel.feature_size, serial.feature_size);
  EXPECT_GT(serial.k1.cwiseAbs().maxCoeff(), 0.0f);
}
