// libFuzzer target for the calibration parser (scripts/fuzz_core.sh). Any input is a Calibration
// or a suiboku::Error naming the file; one that parses writes back to JSON that parses again.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/base/error.hpp"
#include "core/robot/calibration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suiboku;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Calibration c;
  try {
    c = parse_calibration(text, "fuzz.json");
  } catch (const Error& e) {
    if (std::string(e.what()).rfind("fuzz.json", 0) != 0) std::abort();
    return 0;
  }
  parse_calibration(calibration_to_json(c), "again.json");  // throws (a finding) if not
  return 0;
}
