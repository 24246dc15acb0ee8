// What the mesh fuzz targets (fuzz_mesh_loader.cpp, fuzz_mesh_reader.cpp) feed: the first byte
// picks the format (PLY, OFF, OBJ, STL), the rest is the file. Inputs the loader's own checks
// refuse (core/mesh/mesh_file_checks.hpp) give nullopt; the others are written to a temp file
// named for this process and `tag`, whose path is returned (the caller removes it).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "core/base/error.hpp"
#include "core/mesh/mesh_file_checks.hpp"

namespace suiboku::fuzz {

inline std::optional<std::filesystem::path> mesh_file(const std::uint8_t* data, std::size_t size,
                                                      const char* tag) {
  if (size == 0) return std::nullopt;
  static const char* const kExtensions[] = {".ply", ".off", ".obj", ".stl"};
  const std::string ext = kExtensions[data[0] % 4];
  const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    check_mesh_bytes(bytes, ext, "fuzz" + ext);
  } catch (const Error&) {
    return std::nullopt;
  }
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("suiboku-fuzz-" + std::string(tag) + "-" + std::to_string(::getpid()) + ext);
  std::ofstream(file, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file;
}

}  // namespace suiboku::fuzz
