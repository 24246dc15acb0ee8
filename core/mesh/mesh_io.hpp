// Loading meshes from files with assimp: every format assimp reads (OBJ, PLY, STL, OFF, glTF 2,
// ...). The scene graph is flattened with each node's transform, then build_mesh() cleans it.
//
// No file can crash or hang the caller (docs/robustness.md): the file is checked first
// (core/mesh/mesh_file_checks.hpp: regular files only, header counts against the size), assimp
// runs with its data-structure validation in a child process (core/io/isolated_call.hpp) that a
// crash, a time limit or Cancel ends, and what it read is checked again (ids in range, finite and
// bounded coordinates) by build_mesh().
#pragma once

#include <filesystem>
#include <functional>

#include "core/io/isolated_call.hpp"
#include "core/mesh/mesh.hpp"

namespace suiboku {

struct MeshLoadOptions {
  std::function<bool()> cancelled;  // polled every 50 ms while assimp reads; true throws Cancelled
  // Seconds before the reader is abandoned; 0: 30 s plus 4 s per MiB of file.
  double time_limit_s = 0.0;
};

// Throws Error naming `path` and what is wrong when the file is missing, not a regular file,
// unreadable, of an unsupported format, malformed (including a reader crash), has no triangles,
// a face id out of range or a coordinate that is not finite or beyond ±kMaxMeshCoordinate;
// Cancelled when options.cancelled returned true.
Mesh load_mesh(const std::filesystem::path& path, MeshCleanReport* report = nullptr,
               const MeshLoadOptions& options = {});

// load_mesh() in two halves: the constructor checks the file (throwing as load_mesh does) and
// starts the reader's child process; mesh() waits for it and builds the mesh. The caller works
// meanwhile (extract() loads the simplifier). Destroyed before mesh(), it kills the reader.
// `bytes()` is the file as checked, for a hash without reading it again.
class PendingMesh {
 public:
  explicit PendingMesh(const std::filesystem::path& path, const MeshLoadOptions& options = {});
  const std::string& bytes() const { return bytes_; }
  Mesh mesh(MeshCleanReport* report = nullptr);

 private:
  std::string name_, bytes_;
  IsolatedCall reader_;
};

// Writes the mesh's vertices and faces as a binary little-endian PLY (float x y z; uchar count,
// int ids), atomically (core/io/atomic_file.hpp); load_mesh reads it back to the same positions
// and faces (ids renumbered). Throws Error naming `path` when it cannot be written.
void save_mesh_ply(const Mesh& mesh, const std::filesystem::path& path);

}  // namespace suiboku
