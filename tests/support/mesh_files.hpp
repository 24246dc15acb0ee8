// A Mesh written out as the text (or bytes) of a mesh file, for loader tests, fuzzer seeds and
// the mutation corpus.
#pragma once

#include <string>

#include "core/mesh/mesh.hpp"

namespace suiboku::test {

// format: "off", "obj", "stl" (ASCII), "ply" (ASCII), "ply-binary" (little endian).
std::string mesh_file_text(const Mesh& mesh, const std::string& format);

}  // namespace suiboku::test
