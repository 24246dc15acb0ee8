// A project over a real mesh file, for the project file's tests: a one-triangle OBJ written to
// the test's folder, the project's mesh path and SHA-256 set to it; the rest is the defaults.
#pragma once

#include <string>

#include "core/pipeline/project.hpp"
#include "tests/support/temp_dir.hpp"

namespace suiboku::test {

extern const char* const kTriangleObj;  // the mesh's text

Project project_over_triangle(const TempDir& dir, const std::string& mesh_name = "mesh.obj");

}  // namespace suiboku::test
