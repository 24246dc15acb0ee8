#include "core/io/data_files.hpp"

#include <system_error>

// Set for this file only by core/CMakeLists.txt.
#ifndef SUIBOKU_SOURCE_DATA_DIR
#error "SUIBOKU_SOURCE_DATA_DIR must be defined"
#endif
#ifndef SUIBOKU_INSTALL_DATA_DIR_FROM_BIN
#error "SUIBOKU_INSTALL_DATA_DIR_FROM_BIN must be defined"
#endif

namespace suiboku {
namespace {

std::filesystem::path executable_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

}  // namespace

std::vector<std::filesystem::path> data_file_candidates(const std::filesystem::path& relative) {
  std::vector<std::filesystem::path> out;
  if (const std::filesystem::path dir = executable_dir(); !dir.empty())
    out.push_back((dir / SUIBOKU_INSTALL_DATA_DIR_FROM_BIN / relative).lexically_normal());
  out.push_back(std::filesystem::path(SUIBOKU_SOURCE_DATA_DIR) / relative);
  return out;
}

std::filesystem::path data_file(const std::filesystem::path& relative) {
  const std::vector<std::filesystem::path> candidates = data_file_candidates(relative);
  for (const std::filesystem::path& p : candidates) {
    std::error_code ec;
    if (std::filesystem::exists(p, ec)) return p;
  }
  return candidates.front();
}

std::string default_model_path() {
  return data_file("models/simplifier.onnx").string();
}

std::string default_calibration_path() {
  return data_file("resources/calibration.json").string();
}

}  // namespace suiboku
