#include "tests/support/projects.hpp"

#include "core/io/file_hash.hpp"

namespace suiboku::test {

const char* const kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

Project project_over_triangle(const TempDir& dir, const std::string& mesh_name) {
  const auto mesh = dir.write(mesh_name, kTriangleObj);
  Project p;
  p.mesh_path = mesh;
  p.mesh_sha256 = sha256_file(mesh);
  return p;
}

}  // namespace suiboku::test
