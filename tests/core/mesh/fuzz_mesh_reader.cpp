// libFuzzer target for the mesh reader itself, in-process (core/mesh/assimp_reader.hpp): the
// loader's checks, assimp reading the file, the reply decoded and the mesh built and checked. The
// product runs assimp only in the loader's isolated child, so a crash inside assimp here is not a
// crash of Suiboku; scripts/fuzz_core.sh runs this target in libFuzzer's fork mode, keeps going
// past such crashes, and replays every crashing input through the real, forked loader
// (fuzz_mesh_loader), which must turn each into an Error. A crash or sanitizer report in our own
// code, or any exception but suiboku::Error, is a finding. The first byte picks the format.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/base/error.hpp"
#include "core/mesh/assimp_reader.hpp"
#include "core/mesh/mesh_file_checks.hpp"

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
  const std::filesystem::path file =
      dir / ("suiboku-fuzz-reader-" + std::to_string(::getpid()) + ext);
  std::ofstream(file, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    RowMatrixX3f V;
    RowMatrixX3i F;
    decode_mesh_reply(read_mesh_with_assimp(file.string()), file.string(), V, F);
    if (F.rows() > 0) {
      const Mesh m = build_mesh(V, F, file.string(), nullptr);
      if (!m.V.allFinite() || m.V.cwiseAbs().maxCoeff() > kMaxMeshCoordinate) std::abort();
      if (m.F.minCoeff() < 0 || m.F.maxCoeff() >= m.num_vertices()) std::abort();
    }
  } catch (const Error&) {
  }
  std::filesystem::remove(file);
  return 0;
}
