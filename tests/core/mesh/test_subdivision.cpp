#include "core/mesh/subdivision.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/curvature.hpp"
#include "tests/support/shapes.hpp"

using namespace suiboku;

TEST(Subdivision, FourTimesTheFacesAndOneVertexPerEdge) {
  const Mesh m = test::make_icosphere(1, 1.0f);
  const Mesh s = subdivide_loop(m);
  EXPECT_EQ(s.num_faces(), 4 * m.num_faces());
  EXPECT_EQ(s.num_vertices(), m.num_vertices() + m.num_edges());
  // Euler characteristic of a sphere, and every edge between two faces.
  EXPECT_EQ(s.num_vertices() - s.num_edges() + s.num_faces(), 2);
  EXPECT_TRUE(s.boundary_edges.empty());
  EXPECT_EQ(s.non_manifold_edges, 0);
  EXPECT_EQ(subdivide_loop(m, 2).num_faces(), 16 * m.num_faces());
  EXPECT_EQ(subdivide_loop(m, 0).num_faces(), m.num_faces());
}

TEST(Subdivision, ClosedOutwardStaysClosedOutward) {
  const Mesh m = test::make_torus(1.0f, 0.3f, 24, 12);
  ASSERT_TRUE(m.closed_outward);
  const Mesh s = subdivide_loop(m, 2);
  EXPECT_TRUE(s.closed_outward);
  EXPECT_EQ(s.num_faces(), 16 * m.num_faces());
}

TEST(Subdivision, VerticesStayNearTheSphere) {
  const Mesh s = subdivide_loop(test::make_icosphere(3, 2.0f), 2);
  for (int i = 0; i < s.num_vertices(); ++i) {
    const float r = Eigen::Vector3f(s.V.row(i)).norm();
    // Loop's masks pull a convex polyhedron's vertices slightly inwards; never outwards.
    EXPECT_GT(r, 1.98f) << i;
    EXPECT_LT(r, 2.0f + 1e-4f) << i;
  }
}

// The point of Loop over midpoint splitting: the new vertices are not on the old flat facets, so
// the curvature of a subdivided sphere stays 1/r everywhere (midpoint splitting would put most
// vertices on planes, with curvature near 0 there and spikes at the old edges).
TEST(Subdivision, CurvatureStaysSmoothOnASphere) {
  const Mesh s = subdivide_loop(test::make_icosphere(2, 1.0f), 2);
  const Curvature c = compute_curvature(s);
  for (int i = 0; i < s.num_vertices(); ++i) {
    EXPECT_NEAR(c.k1[i], 1.0f, 0.05f) << i;
    EXPECT_NEAR(c.k2[i], 1.0f, 0.05f) << i;
  }
}

// An open cylinder's rims stay its boundary, each rim in its plane and near its circle.
TEST(Subdivision, BoundaryStaysOnTheRims) {
  const Mesh m = test::make_cylinder(1.0f, 2.0f, 32, 4);
  const Mesh s = subdivide_loop(m);
  EXPECT_EQ(s.boundary_edges.size(), 2 * m.boundary_edges.size());
  for (int e : s.boundary_edges)
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3f p = s.V.row(s.E(e, k));
      EXPECT_NEAR(std::abs(p.y()), 1.0f, 1e-5f);
      EXPECT_NEAR(std::hypot(p.x(), p.z()), 1.0f, 0.01f);
    }
}
