#include "core/mesh/mesh_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/base/error.hpp"
#include "tests/support/mesh_files.hpp"
#include "tests/support/shapes.hpp"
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

// The binary PLY comes back through the real loader with the same surface: same counts, same
// bounding sphere and total area, every written vertex found again.
TEST(MeshIo, SavedPlyLoadsBackTheSameMesh) {
  const test::TempDir dir;
  const Mesh m = test::make_torus(1.0f, 0.3f, 20, 10);
  save_mesh_ply(m, dir.file("torus.ply"));
  const std::string text = test::read_text(dir.file("torus.ply"));
  EXPECT_EQ(text.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  const Mesh back = load_mesh(dir.file("torus.ply"));
  ASSERT_EQ(back.num_vertices(), m.num_vertices());
  ASSERT_EQ(back.num_faces(), m.num_faces());
  EXPECT_TRUE(back.closed_outward);
  EXPECT_NEAR(back.point_area.sum(), m.point_area.sum(), 1e-4f);
  EXPECT_NEAR(back.radius, m.radius, 1e-6f);
  // Positions are written bit for bit: sorted rows are equal.
  const auto sorted = [](const Mesh& x) {
    std::vector<std::array<float, 3>> rows;
    for (int i = 0; i < x.num_vertices(); ++i) rows.push_back({x.V(i, 0), x.V(i, 1), x.V(i, 2)});
    std::sort(rows.begin(), rows.end());
    return rows;
  };
  EXPECT_EQ(sorted(back), sorted(m));
}

TEST(MeshIo, SavingIntoAMissingFolderIsAnErrorNamingTheFile) {
  const test::TempDir dir;
  const auto target = dir.file("no/such/folder/x.ply");
  try {
    save_mesh_ply(test::make_cube(1.0f), target);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(target));
}

// The two halves give load_mesh's mesh; the bytes are the file's, for its hash.
TEST(MeshIo, APendingMeshIsTheLoadedMeshAndKeepsTheFilesBytes) {
  const test::TempDir dir;
  const std::string text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";
  const auto file = dir.write("square.obj", text);
  PendingMesh pending(file);
  EXPECT_EQ(pending.bytes(), text);
  const Mesh a = pending.mesh(), b = load_mesh(file);
  EXPECT_EQ(a.V, b.V);
  EXPECT_EQ(a.F, b.F);
  EXPECT_EQ(a.E, b.E);
}

// A file the checks refuse fails in the constructor, before any reader is started.
TEST(MeshIo, APendingMeshRefusesABadFileAtOnce) {
  const test::TempDir dir;
  EXPECT_THROW(PendingMesh(dir.file("missing.obj")), Error);
  EXPECT_THROW(PendingMesh(dir.write("garbage.ply", "ply\nformat nonsense\n")), Error);
}
