#include "core/mesh/mesh_io.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

TEST(MeshIo, LoadsAnObjWithItsGeometry) {
  const test::TempDir dir;
  // A unit square in the z = 0 plane as two triangles, plus a vertex no face uses.
  const auto file =
      dir.write("square.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 5\nf 1 2 3\nf 1 3 4\n");
  const Mesh m = load_mesh(file);
  EXPECT_EQ(m.num_faces(), 2);
  EXPECT_EQ(m.num_vertices(), 4);  // the unused vertex is dropped
  double area = 0.0;
  for (int v = 0; v < m.num_vertices(); ++v) area += m.point_area[v];
  EXPECT_NEAR(area, 1.0, 1e-5);  // by hand: a unit square
  for (int v = 0; v < m.num_vertices(); ++v) EXPECT_NEAR(std::abs(m.N(v, 2)), 1.0f, 1e-5f);
}

TEST(MeshIo, BadFilesAreErrorsNamingTheFile) {
  const test::TempDir dir;
  const auto garbage = dir.write("garbage.ply", "ply\nformat nonsense\n");
  const auto missing = dir.file("missing.obj");
  for (const auto& path : {garbage, missing}) {
    try {
      load_mesh(path);
      FAIL() << "no error for " << path;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos)
          << e.what();
    }
  }
}
