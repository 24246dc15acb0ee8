// libFuzzer target for the mesh reader itself, in-process (core/mesh/assimp_reader.hpp): the
// loader's checks, assimp reading the file, the reply decoded and the mesh built and checked. The
// product runs assimp only in the loader's isolated child, so a crash inside assimp here is not a
// crash of Suiboku; scripts/fuzz_core.sh runs this target in libFuzzer's fork mode, keeps going
// past such crashes, and replays every crashing input through the real, forked loader
// (fuzz_mesh_loader), which must turn each into an Error. A crash or sanitizer report in our own
// code, or any exception but suiboku::Error, is a finding. The first byte picks the format.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>

#include "core/base/error.hpp"
#include "core/mesh/assimp_reader.hpp"
#include "core/mesh/mesh_file_checks.hpp"
#include "tests/core/mesh/fuzz_mesh_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suiboku;
  const auto file = fuzz::mesh_file(data, size, "reader");
  if (!file) return 0;
  try {
    RowMatrixX3f V;
    RowMatrixX3i F;
    decode_mesh_reply(read_mesh_with_assimp(file->string()), file->string(), V, F);
    if (F.rows() > 0) {
      const Mesh m = build_mesh(V, F, file->string(), nullptr);
      if (!m.V.allFinite() || m.V.cwiseAbs().maxCoeff() > kMaxMeshCoordinate) std::abort();
      if (m.F.minCoeff() < 0 || m.F.maxCoeff() >= m.num_vertices()) std::abort();
    }
  } catch (const Error&) {
  }
  std::filesystem::remove(*file);
  return 0;
}
