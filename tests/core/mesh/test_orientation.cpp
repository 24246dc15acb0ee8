#include "core/mesh/orientation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <utility>

#include "tests/support/shapes.hpp"

using namespace suiboku;

namespace {

RowMatrixX3i flipped_rows(const RowMatrixX3i& F, const std::vector<int>& rows) {
  RowMatrixX3i out = F;
  for (int f : rows) std::swap(out(f, 1), out(f, 2));
  return out;
}

std::vector<int> all_rows(const RowMatrixX3i& F) {
  std::vector<int> rows(static_cast<std::size_t>(F.rows()));
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = static_cast<int>(i);
  return rows;
}

// Every edge with two faces is used once in each direction.
bool wound_consistently(const Mesh& m) {
  std::set<std::pair<int, int>> directed;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (!directed.insert({m.F(f, k), m.F(f, (k + 1) % 3)}).second) return false;
  return true;
}

// The unit normal at each position, to compare meshes build_mesh numbered differently.
std::map<std::tuple<float, float, float>, Eigen::Vector3f> normals_by_position(const Mesh& m) {
  std::map<std::tuple<float, float, float>, Eigen::Vector3f> out;
  for (int v = 0; v < m.num_vertices(); ++v) out[{m.V(v, 0), m.V(v, 1), m.V(v, 2)}] = m.N.row(v);
  return out;
}

}  // namespace

TEST(Orientation, AnInsideOutSphereIsTurnedOutward) {
  const Mesh sphere = test::make_icosphere(3, 1.0f);
  MeshCleanReport report;
  const Mesh m =
      build_mesh(sphere.V, flipped_rows(sphere.F, all_rows(sphere.F)), "inside-out", &report);
  EXPECT_EQ(report.flipped_faces, sphere.num_faces());
  EXPECT_EQ(report.non_orientable_edges, 0);
  EXPECT_TRUE(m.closed_outward);
  for (int v = 0; v < m.num_vertices(); ++v)
    EXPECT_GT(m.N.row(v).dot(m.V.row(v).normalized()), 0.99f) << v;
}

TEST(Orientation, AnOutwardMeshIsLeftAsItIs) {
  const Mesh torus = test::make_torus(1.0f, 0.3f, 24, 12);
  Mesh copy = torus;
  const OrientationReport report = orient_faces_outward(copy);
  EXPECT_EQ(report.flipped_faces, 0);
  EXPECT_EQ(report.components, 1);
  EXPECT_EQ(copy.F, torus.F);
}

// Faces flipped at random (a badly exported mesh) are wound back: the result is the original
// mesh, normal for normal.
TEST(Orientation, RandomlyFlippedFacesAreWoundBackConsistently) {
  const Mesh torus = test::make_torus(1.0f, 0.3f, 32, 16);
  std::mt19937 rng(13);
  std::vector<int> rows;
  for (int f = 0; f < torus.num_faces(); ++f)
    if (rng() % 5 < 2) rows.push_back(f);
  ASSERT_GT(rows.size(), 100u);
  MeshCleanReport report;
  const Mesh m = build_mesh(torus.V, flipped_rows(torus.F, rows), "mixed", &report);
  EXPECT_EQ(report.flipped_faces, static_cast<int>(rows.size()));
  EXPECT_TRUE(wound_consistently(m));
  EXPECT_TRUE(m.closed_outward);
  const auto want = normals_by_position(torus), got = normals_by_position(m);
  ASSERT_EQ(want.size(), got.size());
  for (const auto& [p, n] : want) EXPECT_GT(n.dot(got.at(p)), 0.9999f);
}

// An open surface has no volume, but its faces still face away from its centroid.
TEST(Orientation, AnOpenInsideOutCylinderIsTurnedOutward) {
  const Mesh cylinder = test::make_cylinder(1.0f, 1.0f, 24, 4);
  MeshCleanReport report;
  const Mesh m =
      build_mesh(cylinder.V, flipped_rows(cylinder.F, all_rows(cylinder.F)), "open", &report);
  EXPECT_EQ(report.flipped_faces, cylinder.num_faces());
  for (int v = 0; v < m.num_vertices(); ++v) {
    const Eigen::Vector3f radial(m.V(v, 0), 0.0f, m.V(v, 2));
    EXPECT_GT(m.N.row(v).dot(radial.normalized()), 0.9f) << v;
  }
}

// Each connected part is oriented on its own: of two spheres, only the inside-out one turns.
TEST(Orientation, EachComponentIsTurnedOnItsOwn) {
  const Mesh a = test::make_icosphere(2, 1.0f);
  RowMatrixX3f V(2 * a.num_vertices(), 3);
  V << a.V, a.V.rowwise() + Eigen::RowVector3f(3.0f, 0.0f, 0.0f);
  RowMatrixX3i F(2 * a.num_faces(), 3);
  F << a.F, flipped_rows(a.F, all_rows(a.F)).array() + a.num_vertices();
  MeshCleanReport report;
  const Mesh m = build_mesh(V, F, "two spheres", &report);
  EXPECT_EQ(report.flipped_faces, a.num_faces());
  EXPECT_TRUE(m.closed_outward);
  for (int v = 0; v < m.num_vertices(); ++v) {
    const Eigen::Vector3f centre(m.V(v, 0) > 1.5f ? 3.0f : 0.0f, 0.0f, 0.0f);
    EXPECT_GT(m.N.row(v).dot((Eigen::Vector3f(m.V.row(v)) - centre).normalized()), 0.99f) << v;
  }
}

// A flat sheet has no outside: it keeps the side it was stored with, either way round.
TEST(Orientation, AFlatSheetKeepsItsStoredSide) {
  RowMatrixX3f V(9, 3);
  for (int i = 0; i < 9; ++i)
    V.row(i) << static_cast<float>(i % 3), static_cast<float>(i / 3), 0.0f;
  RowMatrixX3i F(8, 3);
  for (int q = 0; q < 4; ++q) {
    const int a = (q / 2) * 3 + q % 2;
    F.row(2 * q) << a, a + 1, a + 4;
    F.row(2 * q + 1) << a, a + 4, a + 3;
  }
  for (const float side : {1.0f, -1.0f}) {
    const RowMatrixX3i stored = side > 0 ? F : flipped_rows(F, all_rows(F));
    MeshCleanReport report;
    const Mesh m = build_mesh(V, stored, "sheet", &report);
    EXPECT_EQ(report.flipped_faces, 0);
    for (int f = 0; f < m.num_faces(); ++f) EXPECT_FLOAT_EQ(m.FN(f, 2), side) << f;
  }
}

// A Möbius strip cannot be oriented: the walk still ends, every face is kept, and the one edge
// left used twice one way is counted.
TEST(Orientation, AMoebiusStripIsCountedNotOrientable) {
  const int n = 24;
  RowMatrixX3f V(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * M_PI * i / n;
    for (int s = 0; s < 2; ++s) {
      const double w = s == 0 ? -0.3 : 0.3, r = 1.0 + w * std::cos(t / 2);
      V.row(2 * i + s) << static_cast<float>(r * std::cos(t)), static_cast<float>(r * std::sin(t)),
          static_cast<float>(w * std::sin(t / 2));
    }
  }
  RowMatrixX3i F(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1;
    // The last quad joins the first with its sides swapped: the half twist.
    const int c = i + 1 < n ? 2 * (i + 1) : 1, d = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    F.row(2 * i) << a, c, b;
    F.row(2 * i + 1) << b, c, d;
  }
  MeshCleanReport report;
  const Mesh m = build_mesh(V, F, "moebius", &report);
  EXPECT_EQ(m.num_faces(), 2 * n);
  EXPECT_EQ(report.non_orientable_edges, 1);
  EXPECT_FALSE(m.closed_outward);
}
