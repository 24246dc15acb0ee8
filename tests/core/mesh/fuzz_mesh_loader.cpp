// libFuzzer target for the mesh loader (scripts/fuzz_core.sh builds it with clang,
// -fsanitize=fuzzer,address,undefined). The first byte picks the format (PLY, OFF, OBJ, STL), the
// rest is the file. load_mesh must either return a mesh whose every face id is in range and
// whose every coordinate is finite and bounded, or throw suiboku::Error; anything else (another
// exception, a crash or sanitizer report in our checks, a hang) is a finding. Files that pass the
// checks are read by assimp in its child process (core/io/isolated_call.hpp).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/base/error.hpp"
#include "core/mesh/mesh_file_checks.hpp"
#include "core/mesh/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suiboku;
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".ply", ".off", ".obj", ".stl"};
  const std::string ext = kExtensions[data[0] % 4];
  const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    check_mesh_bytes(bytes, ext, "fuzz" + ext);
  } catch (const Error&) {
    return 0;
  }
  static const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::filesystem::path file = dir / ("suiboku-fuzz-" + std::to_string(::getpid()) + ext);
  std::ofstream(file, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    MeshLoadOptions options;
    options.time_limit_s = 10.0;
    const Mesh m = load_mesh(file, nullptr, options);
    if (m.num_faces() == 0 || !m.V.allFinite() || m.V.cwiseAbs().maxCoeff() > kMaxMeshCoordinate)
      std::abort();
    if (m.F.minCoeff() < 0 || m.F.maxCoeff() >= m.num_vertices()) std::abort();
  } catch (const Error&) {
  }
  std::filesystem::remove(file);
  return 0;
}
