// libFuzzer target for loading a simplifier model (scripts/fuzz_core.sh): the input is written as
// an .onnx file beside a valid sidecar and loaded (which runs one probe image through it). It must
// load or throw suiboku::Error naming the model; anything else is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/base/error.hpp"
#include "core/simplify/simplifier.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suiboku;
  static const std::filesystem::path model =
      std::filesystem::temp_directory_path() /
      ("suiboku-fuzz-" + std::to_string(::getpid()) + ".onnx");
  static const bool sidecar = [] {
    std::ofstream(simplifier_sidecar(model)) << R"({"input_mean": 0.9, "input_std": 0.2})";
    return true;
  }();
  (void)sidecar;
  std::ofstream(model, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const Simplifier s(model);
  } catch (const Error& e) {
    if (std::string(e.what()).find(model.string()) == std::string::npos) std::abort();
  }
  return 0;
}
