// libFuzzer target for the mesh loader (scripts/fuzz_core.sh builds it with clang,
// -fsanitize=fuzzer,address,undefined). The first byte picks the format (PLY, OFF, OBJ, STL), the
// rest is the file. load_mesh must either return a mesh whose every face id is in range and
// whose every coordinate is finite and bounded, or throw suiboku::Error; anything else (another
// exception, a crash or sanitizer report in our checks, a hang) is a finding. Files that pass the
// checks are read by assimp in its child process (core/io/isolated_call.hpp).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>

#include "core/base/error.hpp"
#include "core/mesh/mesh_file_checks.hpp"
#include "core/mesh/mesh_io.hpp"
#include "tests/core/mesh/fuzz_mesh_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suiboku;
  const auto file = fuzz::mesh_file(data, size, "loader");
  if (!file) return 0;
  try {
    MeshLoadOptions options;
    options.time_limit_s = 10.0;
    const Mesh m = load_mesh(*file, nullptr, options);
    if (m.num_faces() == 0 || !m.V.allFinite() || m.V.cwiseAbs().maxCoeff() > kMaxMeshCoordinate)
      std::abort();
    if (m.F.minCoeff() < 0 || m.F.maxCoeff() >= m.num_vertices()) std::abort();
  } catch (const Error&) {
  }
  std::filesystem::remove(*file);
  return 0;
}
