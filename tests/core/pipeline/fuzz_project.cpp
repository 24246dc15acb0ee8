// libFuzzer target for the project parser (scripts/fuzz_core.sh). Any input is a Project or a
// suiboku::Error naming the file; a project that parses writes back to JSON that parses to the
// same strokes. Any other exception, crash or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/base/error.hpp"
#include "core/pipeline/project.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suiboku;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Project p;
  try {
    p = project_from_json(text, "/fuzz/f.suiboku");
  } catch (const Error& e) {
    if (std::string(e.what()).rfind("/fuzz/f.suiboku", 0) != 0) std::abort();
    return 0;
  }
  const Project back = project_from_json(project_to_json(p, "/fuzz/f.suiboku"), "/fuzz/f.suiboku");
  if (!(back.strokes == p.strokes)) std::abort();
  return 0;
}
