#include "core/mesh/subdivision.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

namespace {

// The same 1-to-4 split without Loop's masks: every new vertex on an old flat facet.
Mesh subdivide_midpoints(const Mesh& m) {
  const int n = m.num_vertices();
  RowMatrixX3f V(n + m.num_edges(), 3);
  V.topRows(n) = m.V;
  for (int e = 0; e < m.num_edges(); ++e)
    V.row(n + e) = 0.5f * (m.V.row(m.E(e, 0)) + m.V.row(m.E(e, 1)));
  RowMatrixX3i F(4 * m.num_faces(), 3);
  for (int f = 0; f < m.num_faces(); ++f) {
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    const int ab = n + m.FE(f, 0), bc = n + m.FE(f, 1), ca = n + m.FE(f, 2);
    F.row(4 * f) << a, ab, ca;
    F.row(4 * f + 1) << b, bc, ab;
    F.row(4 * f + 2) << c, ca, bc;
    F.row(4 * f + 3) << ab, bc, ca;
  }
  return build_mesh(V, F, "midpoints");
}

// The largest relative departure of the principal curvatures from 1/r over the vertices.
float worst_curvature_error(const Mesh& m, float r) {
  const Curvature c = compute_curvature(m);
  float worst = 0.0f;
  for (int i = 0; i < m.num_vertices(); ++i)
    worst = std::max({worst, std::abs(c.k1[i] * r - 1.0f), std::abs(c.k2[i] * r - 1.0f)});
  return worst;
}

}  // namespace

// The point of Loop over midpoint splitting: the new vertices are not on the old flat facets, so
// the curvature of a subdivided sphere stays near 1/r everywhere (Loop's limit surface is not
// quite a sphere: about 10 % off near the icosahedron's valence-5 vertices), while midpoint
// splitting puts most vertices on planes, curvature near 0 there and spikes at the old edges.
TEST(Subdivision, CurvatureStaysSmoothOnASphere) {
  const Mesh sphere = test::make_icosphere(2, 1.0f);
  EXPECT_LT(worst_curvature_error(subdivide_loop(sphere, 2), 1.0f), 0.15f);
  EXPECT_GT(worst_curvature_error(subdivide_midpoints(subdivide_midpoints(sphere)), 1.0f), 0.5f);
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
