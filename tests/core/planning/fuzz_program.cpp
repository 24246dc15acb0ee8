// libFuzzer target for the robot program parser (scripts/fuzz_core.sh). Any input is a
// RobotProgram or a suiboku::Error naming the file; one that parses writes back to JSON that
// parses to as many motions.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/base/error.hpp"
#include "core/planning/robot_program.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suiboku;
  const std::string text(reinterpret_cast<const char*>(data), size);
  RobotProgram p;
  try {
    p = parse_program(text, "fuzz.json");
  } catch (const Error& e) {
    if (std::string(e.what()).rfind("fuzz.json", 0) != 0) std::abort();
    return 0;
  }
  if (parse_program(program_to_json(p), "again.json").motions.size() != p.motions.size())
    std::abort();
  return 0;
}
