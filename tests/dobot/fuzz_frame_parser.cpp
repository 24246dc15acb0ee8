// libFuzzer target for the Dobot frame parser (scripts/fuzz.sh builds it with clang,
// -fsanitize=fuzzer,address,undefined). The input is split into chunks whose sizes come from
// the input itself; every frame the parser yields must re-encode to bytes that parse back to the
// same frame, and the parser must never hold more than it was fed.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "dobot/protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suiboku::dobot;
  FrameParser parser;
  std::size_t fed = 0, at = 0;
  while (at < size) {
    const std::size_t chunk = 1 + data[at] % 23;
    const std::size_t n = std::min(chunk, size - at);
    parser.feed(std::span(data + at, n));
    fed += n;
    at += n;
    while (auto f = parser.next()) {
      const auto bytes = encode(*f);
      FrameParser again;
      again.feed(bytes);
      const auto back = again.next();
      if (!back || !(*back == *f) || again.next()) std::abort();
    }
    if (parser.buffered() > fed) std::abort();
  }
  return 0;
}
