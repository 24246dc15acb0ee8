#include "core/mesh/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh_io.hpp"
#include "tests/support/shapes.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;
using suiboku::test::TempDir;

namespace {

// A unit cube [-1,1]³ as 8 corners and 12 outward triangles.
const float kCorners[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                              {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
const int kTris[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                          {3, 6, 2}, {3, 7, 6}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};

std::string cube_obj() {
  std::ostringstream s;
  for (const auto& c : kCorners) s << "v " << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  for (const auto& t : kTris) s << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return s.str();
}
std::string cube_off() {
  std::ostringstream s;
  s << "OFF\n8 12 0\n";
  for (const auto& c : kCorners) s << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  for (const auto& t : kTris) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return s.str();
}
std::string cube_ply() {
  std::ostringstream s;
  s << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty "
       "float z\n"
       "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& c : kCorners) s << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  for (const auto& t : kTris) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return s.str();
}
// STL repeats the corners per triangle (36 vertices): loading must weld them back to 8.
std::string cube_stl() {
  std::ostringstream s;
  s << "solid cube\n";
  for (const auto& t : kTris) {
    s << "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k)
      s << "vertex " << kCorners[t[k]][0] << ' ' << kCorners[t[k]][1] << ' ' << kCorners[t[k]][2]
        << '\n';
    s << "endloop\nendfacet\n";
  }
  s << "endsolid cube\n";
  return s.str();
}

std::string base64(const std::string& in) {
  static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    for (int k = 3; k >= 0; --k) out += tbl[(v >> (6 * k)) & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += tbl[(v >> 18) & 63];
    out += tbl[(v >> 12) & 63];
    out += i + 1 < in.size() ? tbl[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// glTF 2 with the cube mesh instanced by two nodes: one translated by +10 in x, under a parent
// scaled by 2. Flattening must apply both transforms.
std::string cube_gltf() {
  std::string buffer;
  for (const auto& c : kCorners)
    for (float x : c) buffer.append(reinterpret_cast<const char*>(&x), 4);
  for (const auto& t : kTris)
    for (int k = 0; k < 3; ++k) {
      const auto idx = static_cast<unsigned short>(t[k]);
      buffer.append(reinterpret_cast<const char*>(&idx), 2);
    }
  std::ostringstream s;
  s << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
    << R"("nodes":[{"scale":[2,2,2],"children":[1,2]},{"mesh":0},{"mesh":0,"translation":[10,0,0]}],)"
    << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
    << R"("buffers":[{"byteLength":)" << buffer.size()
    << R"(,"uri":"data:application/octet-stream;base64,)" << base64(buffer) << R"("}],)"
    << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96},{"buffer":0,"byteOffset":96,"byteLength":72}],)"
    << R"("accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3","min":[-1,-1,-1],"max":[1,1,1]},)"
    << R"({"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"}]})";
  return s.str();
}

}  // namespace

class MeshFormats : public ::testing::TestWithParam<std::string> {};

TEST_P(MeshFormats, LoadsTheCubeWelded) {
  TempDir dir;
  const std::string ext = GetParam();
  const std::string text = ext == "obj"   ? cube_obj()
                           : ext == "off" ? cube_off()
                           : ext == "ply" ? cube_ply()
                                          : cube_stl();
  MeshCleanReport report;
  const Mesh m = load_mesh(dir.write("cube." + ext, text), &report);
  EXPECT_EQ(m.num_vertices(), 8);
  EXPECT_EQ(m.num_faces(), 12);
  EXPECT_EQ(m.num_edges(), 18);
  EXPECT_TRUE(m.boundary_edges.empty());
  EXPECT_EQ(m.non_manifold_edges, 0);
  EXPECT_NEAR(m.radius, std::sqrt(3.0f), 1e-5);
  EXPECT_NEAR(m.center.norm(), 0.0f, 1e-6);
  EXPECT_NEAR(m.point_area.sum(), 24.0f, 1e-4);  // surface area of the cube
  if (ext == "stl") {
    EXPECT_EQ(report.welded_vertices, 28);
  }
  // Every corner normal points outward along the diagonal.
  for (int v = 0; v < 8; ++v) EXPECT_GT(m.N.row(v).dot(m.V.row(v).normalized()), 0.99f);
}

INSTANTIATE_TEST_SUITE_P(AssimpFormats, MeshFormats, ::testing::Values("obj", "off", "ply", "stl"));

TEST(Mesh, GltfSceneIsFlattenedWithNodeTransforms) {
  TempDir dir;
  const Mesh m = load_mesh(dir.write("two_cubes.gltf", cube_gltf()));
  EXPECT_EQ(m.num_vertices(), 16);
  EXPECT_EQ(m.num_faces(), 24);
  const Eigen::Vector3f lo = m.V.colwise().minCoeff(), hi = m.V.colwise().maxCoeff();
  EXPECT_NEAR(lo.x(), -2.0f, 1e-5);  // scale 2 applied to the first instance
  EXPECT_NEAR(hi.x(), 22.0f, 1e-5);  // (10 + 1) · 2 for the translated one
  EXPECT_NEAR(hi.y(), 2.0f, 1e-5);
}

TEST(Mesh, DropsDegenerateFacesAndUnusedVertices) {
  RowMatrixX3f V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 9, 9, 9;  // vertex 4 is unused
  RowMatrixX3i F(3, 3);
  F << 0, 1, 2,  // good
      0, 1, 3,   // collinear: zero area
      1, 1, 2;   // repeated vertex
  MeshCleanReport report;
  const Mesh m = build_mesh(V, F, "inline", &report);
  EXPECT_EQ(m.num_faces(), 1);
  EXPECT_EQ(report.degenerate_faces, 2);
  EXPECT_EQ(m.num_vertices(), 3);
  EXPECT_EQ(m.boundary_edges.size(), 3u);
}

TEST(Mesh, SphereNormalsAreRadialAndAreasSumToTheSurface) {
  const Mesh m = test::make_icosphere(4, 2.0f);
  for (int v = 0; v < m.num_vertices(); ++v)
    EXPECT_GT(m.N.row(v).dot(m.V.row(v).normalized()), 0.9999f);
  // The inscribed polyhedron has slightly less area than the sphere (4π·4).
  EXPECT_NEAR(m.point_area.sum(), 16.0f * std::numbers::pi_v<float>,
              0.01f * 16.0f * std::numbers::pi_v<float>);
  float face_area = 0.0f;
  for (int f = 0; f < m.num_faces(); ++f) face_area += m.corner_area.row(f).sum();
  EXPECT_NEAR(face_area, m.point_area.sum(), 1e-3);
  EXPECT_TRUE(m.boundary_edges.empty());
  // Adjacency: every vertex lists exactly the faces that contain it.
  for (int v = 0; v < m.num_vertices(); ++v)
    for (int o = m.vertex_face_offsets[static_cast<std::size_t>(v)];
         o < m.vertex_face_offsets[static_cast<std::size_t>(v) + 1]; ++o) {
      const int f = m.vertex_faces[static_cast<std::size_t>(o)];
      EXPECT_TRUE(m.F(f, 0) == v || m.F(f, 1) == v || m.F(f, 2) == v);
    }
}

TEST(Mesh, OpenCylinderHasTwoBoundaryLoops) {
  const Mesh m = test::make_cylinder(1.0f, 2.0f, 24, 4);
  EXPECT_EQ(m.boundary_edges.size(), 48u);
}

TEST(Mesh, ShippedModelsLoad) {
  for (const char* name : {"bunny.ply", "teapot.ply", "elephant.ply"}) {
    const Mesh m = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / name);
    EXPECT_GT(m.num_faces(), 10000) << name;
    EXPECT_GT(m.radius, 0.0f) << name;
  }
  const Mesh bunny = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
  EXPECT_EQ(bunny.num_faces(), 75408);
  EXPECT_EQ(bunny.num_vertices(), 37706);
}

TEST(Mesh, ClosedOutwardIsDetected) {
  EXPECT_TRUE(test::make_cube(1.0f, 2).closed_outward);
  EXPECT_TRUE(test::make_icosphere(2, 1.0f).closed_outward);
  EXPECT_FALSE(test::make_cylinder(1.0f, 1.0f, 16, 2).closed_outward);  // open
  // Inside out, or one face wound the wrong way: build_mesh turns the faces (test_orientation).
  Mesh cube = test::make_cube(1.0f, 1);
  RowMatrixX3i flipped = cube.F;
  flipped.col(1).swap(flipped.col(2));
  MeshCleanReport report;
  EXPECT_TRUE(build_mesh(cube.V, flipped, "inside-out", &report).closed_outward);
  EXPECT_EQ(report.flipped_faces, 12);
  RowMatrixX3i mixed = cube.F;
  std::swap(mixed(0, 1), mixed(0, 2));
  EXPECT_TRUE(build_mesh(cube.V, mixed, "one face flipped", &report).closed_outward);
  EXPECT_EQ(report.flipped_faces, 1);
  // Two faces on one edge pair up; a third makes the mesh non-manifold, never closed.
  RowMatrixX3f V3(cube.V.rows() + 1, 3);
  V3 << cube.V, Eigen::RowVector3f(0.0f, 0.0f, 3.0f);
  RowMatrixX3i F3(cube.F.rows() + 1, 3);
  F3 << cube.F, Eigen::RowVector3i(cube.F(0, 0), cube.F(0, 1), static_cast<int>(cube.V.rows()));
  EXPECT_FALSE(build_mesh(V3, F3, "fin").closed_outward);
}

TEST(Mesh, OppositeVerticesListTheRestOfEachFace) {
  const Mesh m = test::make_torus(1.0f, 0.3f, 12, 8);
  for (int v = 0; v < m.num_vertices(); ++v)
    for (int o = m.vertex_face_offsets[static_cast<std::size_t>(v)];
         o < m.vertex_face_offsets[static_cast<std::size_t>(v) + 1]; ++o) {
      const int f = m.vertex_faces[static_cast<std::size_t>(o)];
      const Eigen::Vector2i ab = m.vertex_face_opposite[static_cast<std::size_t>(o)];
      const int k = m.F(f, 0) == v ? 0 : (m.F(f, 1) == v ? 1 : 2);
      EXPECT_EQ(ab[0], m.F(f, (k + 1) % 3));
      EXPECT_EQ(ab[1], m.F(f, (k + 2) % 3));
    }
}

TEST(Mesh, CancellingFaceNormalsStillGiveAUnitNormal) {
  // One triangle and its mirror image on the same three vertices: the weighted normals cancel
  // exactly at every vertex.
  RowMatrixX3f V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0.5f, 1, 0;
  RowMatrixX3i F(2, 3);
  F << 0, 1, 2, 1, 0, 2;
  const Mesh m = build_mesh(V, F, "folded");
  for (int v = 0; v < m.num_vertices(); ++v) {
    EXPECT_NEAR(m.N.row(v).norm(), 1.0f, 1e-5f) << v;
    EXPECT_NEAR(std::abs(m.N(v, 2)), 1.0f, 1e-5f) << v;
  }
  EXPECT_TRUE(compute_curvature(m).k1.allFinite());
}

namespace {

// Edges by another route: a map from (lo, hi) to the faces and corners that have it, in face
// order, which lists edges in (lo, hi) order as compute_adjacency promises.
void expect_adjacency_as_a_map_gives(const Mesh& m) {
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> by_edge;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      by_edge[{std::min(a, b), std::max(a, b)}].push_back({f, k});
    }
  ASSERT_EQ(m.E.rows(), static_cast<Eigen::Index>(by_edge.size()));
  int e = 0, boundary = 0, non_manifold = 0;
  for (const auto& [ends, uses] : by_edge) {
    EXPECT_EQ(m.E(e, 0), ends.first);
    EXPECT_EQ(m.E(e, 1), ends.second);
    EXPECT_EQ(m.EF(e, 0), uses[0].first);
    EXPECT_EQ(m.EF(e, 1), uses.size() > 1 ? uses[1].first : -1);
    for (const auto& [f, k] : uses) EXPECT_EQ(m.FE(f, k), e);
    boundary += uses.size() == 1;
    non_manifold += uses.size() > 2;
    ++e;
  }
  EXPECT_EQ(static_cast<int>(m.boundary_edges.size()), boundary);
  EXPECT_EQ(m.non_manifold_edges, non_manifold);
}

}  // namespace

TEST(Mesh, AdjacencyListsEachEdgeOnceInVertexOrderWithItsFaces) {
  expect_adjacency_as_a_map_gives(test::make_icosphere(3, 1.0f));
  expect_adjacency_as_a_map_gives(test::make_cylinder(1.0f, 2.0f, 24, 6));  // two boundary loops
  // Three triangles on one edge (non-manifold) and a lone one.
  RowMatrixX3f V(6, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 3, 3, 3;
  RowMatrixX3i F(4, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4, 2, 4, 5;
  expect_adjacency_as_a_map_gives(build_mesh(V, F, "fan"));
  expect_adjacency_as_a_map_gives(
      load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply"));
}
