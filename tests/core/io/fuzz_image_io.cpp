// libFuzzer target for the image readers (scripts/fuzz_core.sh): libpng's and TurboJPEG's
// decoding of any bytes, as gray and as colour. Any input is an 8-bit image of the asked channels
// within the pixel limit, or a suiboku::Error naming the file.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/io/image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace suiboku;
  const std::vector<unsigned char> bytes(data, data + size);
  for (const bool gray : {true, false}) {
    try {
      const cv::Mat m = decode_image(bytes, gray, "fuzz.img");
      if (m.empty() || m.depth() != CV_8U || m.channels() != (gray ? 1 : 3) ||
          static_cast<std::uint64_t>(m.total()) > (1ull << 28))
        std::abort();
    } catch (const Error& e) {
      if (std::string(e.what()).rfind("fuzz.img", 0) != 0) std::abort();
    }
  }
  return 0;
}
