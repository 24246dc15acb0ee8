#include "core/mesh/mesh_io.hpp"

#include "core/base/error.hpp"
#include "core/mesh/assimp_reader.hpp"
#include "core/mesh/mesh_file_checks.hpp"

namespace suiboku {

Mesh load_mesh(const std::filesystem::path& path, MeshCleanReport* report,
               const MeshLoadOptions& options) {
  const std::string name = path.string();
  check_mesh_file(path);
  IsolatedCallOptions isolated;
  isolated.cancelled = options.cancelled;
  isolated.time_limit_s =
      options.time_limit_s > 0
          ? options.time_limit_s
          : 30.0 + 4.0 * static_cast<double>(std::filesystem::file_size(path)) / (1 << 20);
  const std::string bytes =
      run_isolated([&] { return read_mesh_with_assimp(name); }, name, "the mesh reader", isolated);
  RowMatrixX3f V;
  RowMatrixX3i F;
  decode_mesh_reply(bytes, name, V, F);
  if (F.rows() == 0) throw file_error(name, "contains no triangles");
  return build_mesh(V, F, name, report);
}

}  // namespace suiboku
