// Loading meshes from files with assimp: every format assimp reads (OBJ, PLY, STL, OFF, glTF 2,
// ...). The scene graph is flattened with each node's transform, then build_mesh() cleans it.
#pragma once

#include <filesystem>

#include "core/mesh/mesh.hpp"

namespace suiboku {

// Throws Error naming `path` when the file is missing, unreadable, of an unsupported format,
// has no triangles, or has a coordinate that is NaN or infinite.
Mesh load_mesh(const std::filesystem::path& path, MeshCleanReport* report = nullptr);

}  // namespace suiboku
