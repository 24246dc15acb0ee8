// Checks on a mesh file before any reader touches it, so that no file can make the reader
// block, allocate without bound or index out of range (docs/robustness.md):
//   - a regular file only (a FIFO or device is refused from its stat, never opened);
//   - PLY: a well-formed header ending in end_header, every element's count against the bytes
//     that follow it (at least 1 byte per ASCII value, the exact type sizes in binary);
//   - OFF: the counts against the file size, then every vertex line (3 finite numbers) and face
//     line (a size >= 3 and that many vertex ids in [0, vertex count)) scanned;
//   - binary STL: the triangle count against the file size.
// Other formats (OBJ, glTF, ...) get the regular-file check; what assimp reads of them is checked
// after reading (core/mesh/mesh.hpp's build_mesh: ids in range, finite bounded coordinates).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace suiboku {

// Returns the file's bytes once checked; throws Error naming `path` and what is wrong.
std::string read_checked_mesh_file(const std::filesystem::path& path);

// The same checks on a file's bytes (`name` for messages; `extension` lower-case with the dot).
void check_mesh_bytes(std::string_view bytes, std::string_view extension, const std::string& name);

}  // namespace suiboku
