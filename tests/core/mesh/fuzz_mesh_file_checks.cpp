// libFuzzer target for the checks the mesh loader makes in the caller's own process before any
// third-party reader sees the file (core/mesh/mesh_file_checks.hpp: header counts against the
// size, indices, coordinates). These run unisolated, so they must never crash, hang or throw
// anything but suiboku::Error naming the file. Fast enough for long runs; fuzz_mesh_loader.cpp
// covers the whole load through the forked reader at a few dozen runs a second.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/base/error.hpp"
#include "core/mesh/mesh_file_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suiboku;
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".ply", ".off", ".obj", ".stl"};
  const std::string ext = kExtensions[data[0] % 4];
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    check_mesh_bytes(bytes, ext, "fuzz" + ext);
  } catch (const Error& e) {
    if (std::string_view(e.what()).rfind("fuzz" + ext, 0) != 0) std::abort();
  }
  return 0;
}
