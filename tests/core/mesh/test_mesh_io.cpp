#include "core/mesh/mesh_io.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/mesh_files.hpp"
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

TEST(MeshIo, BadFilesAreErrorsStartingWithTheFileAndNamingTheFault) {
  const test::TempDir dir;
  test::expect_mesh_refused(dir.file("missing.obj"), "no such file");
  test::expect_mesh_refused(dir.path(), "directory");
  const struct {
    std::string name, text, fault;
  } files[] = {
      {"garbage.ply", "ply\nformat nonsense\n", "format"},
      {"noise.xyz123", std::string("\x01\x02garbage\xff\xfe", 12), "not a mesh assimp can read"},
      {"broken.ply", "ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n",
       "element vertex: has a count but no properties"},
      {"points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n", "no triangles"},
      {"flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "no triangles"},  // degenerate only
      {"nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "not a finite number"},
      {"inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n", "not a finite number"},
  };
  for (const auto& f : files) test::expect_mesh_refused(dir.write(f.name, f.text), f.fault);
}
