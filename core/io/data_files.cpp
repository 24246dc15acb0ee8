#include "core/io/data_files.hpp"

#include <system_error>

// Set for this file only by core/CMakeLists.txt.
#ifndef SUIBOKU_SOURCE_DATA_DIR
#error "SUIBOKU_SOURCE_DATA_DIR must be defined"
#endif
#if !defined(SUIBOKU_INSTALL_DATA_DIR_FROM_BIN) || !defined(SUIBOKU_INSTALL_DOC_DIR_FROM_BIN)
#error "SUIBOKU_INSTALL_DATA_DIR_FROM_BIN and SUIBOKU_INSTALL_DOC_DIR_FROM_BIN must be defined"
#endif

namespace suiboku {
namespace {

std::filesystem::path executable_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

std::vector<std::filesystem::path> candidates(const char* installed_from_bin,
                                              const std::filesystem::path& relative) {
  std::vector<std::filesystem::path> out;
  if (const std::filesystem::path dir = executable_dir(); !dir.empty())
    out.push_back((dir / installed_from_bin / relative).lexically_normal());
  out.push_back(std::filesystem::path(SUIBOKU_SOURCE_DATA_DIR) / relative);
  return out;
}

std::filesystem::path first_existing(const std::vector<std::filesystem::path>& candidates) {
  for (const std::filesystem::path& p : candidates) {
    std::error_code ec;
    if (std::filesystem::exists(p, ec)) return p;
  }
  return candidates.front();
}

}  // namespace

std::vector<std::filesystem::path> data_file_candidates(const std::filesystem::path& relative) {
  return candidates(SUIBOKU_INSTALL_DATA_DIR_FROM_BIN, relative);
}

std::filesystem::path data_file(const std::filesystem::path& relative) {
  return first_existing(data_file_candidates(relative));
}

std::filesystem::path doc_file(const std::filesystem::path& relative) {
  return first_existing(candidates(SUIBOKU_INSTALL_DOC_DIR_FROM_BIN, relative));
}

std::string default_model_path() {
  return data_file("models/simplifier.onnx").string();
}

std::string default_calibration_path() {
  return data_file("resources/calibration.json").string();
}

}  // namespace suiboku
