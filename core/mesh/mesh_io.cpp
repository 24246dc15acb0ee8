#include "core/mesh/mesh_io.hpp"

#include <bit>
#include <cstring>
#include <string>

#include "core/base/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/mesh/assimp_reader.hpp"
#include "core/mesh/mesh_file_checks.hpp"

namespace suiboku {

namespace {

IsolatedCallOptions reader_options(const std::filesystem::path& path,
                                   const MeshLoadOptions& options) {
  IsolatedCallOptions isolated;
  isolated.cancelled = options.cancelled;
  isolated.time_limit_s =
      options.time_limit_s > 0
          ? options.time_limit_s
          : 30.0 + 4.0 * static_cast<double>(std::filesystem::file_size(path)) / (1 << 20);
  return isolated;
}

}  // namespace

PendingMesh::PendingMesh(const std::filesystem::path& path, const MeshLoadOptions& options)
    : name_(path.string()),
      bytes_(read_checked_mesh_file(path)),
      reader_([name = name_] { return read_mesh_with_assimp(name); }, name_, "the mesh reader",
              reader_options(path, options)) {}

Mesh PendingMesh::mesh(MeshCleanReport* report) {
  const std::string reply = reader_.result();
  RowMatrixX3f V;
  RowMatrixX3i F;
  decode_mesh_reply(reply, name_, V, F);
  if (F.rows() == 0) throw file_error(name_, "contains no triangles");
  return build_mesh(V, F, name_, report);
}

Mesh load_mesh(const std::filesystem::path& path, MeshCleanReport* report,
               const MeshLoadOptions& options) {
  return PendingMesh(path, options).mesh(report);
}

void save_mesh_ply(const Mesh& mesh, const std::filesystem::path& path) {
  static_assert(std::endian::native == std::endian::little, "binary PLY is written as-is");
  const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                             std::to_string(mesh.num_vertices()) +
                             "\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face " +
                             std::to_string(mesh.num_faces()) +
                             "\nproperty list uchar int vertex_indices\nend_header\n";
  constexpr std::size_t kFaceBytes = 1 + 3 * sizeof(int);
  std::string bytes = header;
  const std::size_t vertex_bytes = static_cast<std::size_t>(mesh.V.size()) * sizeof(float);
  bytes.resize(header.size() + vertex_bytes +
               static_cast<std::size_t>(mesh.num_faces()) * kFaceBytes);
  std::memcpy(bytes.data() + header.size(), mesh.V.data(), vertex_bytes);  // row-major x y z
  char* out = bytes.data() + header.size() + vertex_bytes;
  for (int f = 0; f < mesh.num_faces(); ++f, out += kFaceBytes) {
    out[0] = 3;
    const int ids[3] = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
    std::memcpy(out + 1, ids, sizeof ids);
  }
  write_file_atomically(path, bytes);
}

}  // namespace suiboku
