#include "core/io/image_io.hpp"

#include <png.h>
#include <turbojpeg.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/io/atomic_file.hpp"

// libpng's simplified API and TurboJPEG rather than OpenCV's imgcodecs: imgcodecs brings 139
// shared libraries (GDAL, codecs of every kind) whose loading cost every suiboku-cli run about
// 0.2 s here (docs/benchmarks.md, "Startup"); these two are what the PNG and JPEG files need.
namespace suiboku {
namespace {

constexpr std::uint64_t kMaxPixels = 1ull << 28;  // 268 M pixels: a 16384² photo
constexpr std::uint32_t kMaxSide = 65535;

void write_bytes(const std::filesystem::path& path, const void* data, std::size_t size) {
  write_file_atomically(path, std::string_view(static_cast<const char*>(data), size));
}

void check_size(const std::filesystem::path& path, std::uint64_t w, std::uint64_t h) {
  if (w == 0 || h == 0 || w > kMaxSide || h > kMaxSide || w * h > kMaxPixels)
    throw file_error(path.string(), "an image of " + std::to_string(w) + "x" + std::to_string(h) +
                                        " pixels is too large to read (at most " +
                                        std::to_string(kMaxPixels) + " pixels)");
}

cv::Mat decode_png(const std::vector<unsigned char>& bytes, bool gray,
                   const std::filesystem::path& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
    throw file_error(path.string(), std::string("not a readable PNG image: ") + image.message);
  try {
    check_size(path, image.width, image.height);
  } catch (...) {
    png_image_free(&image);
    throw;
  }
  // Colour is kept as colour and then converted with OpenCV's weights, as imread did; alpha is
  // dropped, not composited.
  const bool colour = image.format & PNG_FORMAT_FLAG_COLOR;
  image.format = colour ? PNG_FORMAT_BGRA : PNG_FORMAT_GA;
  cv::Mat read(static_cast<int>(image.height), static_cast<int>(image.width),
               colour ? CV_8UC4 : CV_8UC2);
  if (!png_image_finish_read(&image, nullptr, read.data, static_cast<png_int_32>(read.step[0]),
                             nullptr))
    throw file_error(path.string(), std::string("not a readable PNG image: ") + image.message);
  cv::Mat out;
  if (colour) {
    cv::cvtColor(read, out, gray ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGRA2BGR);
    return out;
  }
  cv::extractChannel(read, out, 0);
  if (!gray) cv::cvtColor(out, out, cv::COLOR_GRAY2BGR);
  return out;
}

struct TjHandle {
  tjhandle h;
  ~TjHandle() {
    if (h) tjDestroy(h);
  }
};

cv::Mat decode_jpeg(const std::vector<unsigned char>& bytes, bool gray,
                    const std::filesystem::path& path) {
  const TjHandle tj{tjInitDecompress()};
  if (!tj.h) throw file_error(path.string(), "cannot start the JPEG decoder");
  int w = 0, h = 0, subsampling = 0, colourspace = 0;
  if (tjDecompressHeader3(tj.h, bytes.data(), static_cast<unsigned long>(bytes.size()), &w, &h,
                          &subsampling, &colourspace) != 0)
    throw file_error(path.string(),
                     std::string("not a readable JPEG image: ") + tjGetErrorStr2(tj.h));
  check_size(path, static_cast<std::uint64_t>(std::max(w, 0)),
             static_cast<std::uint64_t>(std::max(h, 0)));
  cv::Mat out(h, w, gray ? CV_8UC1 : CV_8UC3);
  // A warning (a truncated or slightly corrupt file that still decodes) is accepted, as imread
  // did; an error is not.
  if (tjDecompress2(tj.h, bytes.data(), static_cast<unsigned long>(bytes.size()), out.data, w,
                    static_cast<int>(out.step[0]), h, gray ? TJPF_GRAY : TJPF_BGR, 0) != 0 &&
      tjGetErrorCode(tj.h) != TJERR_WARNING)
    throw file_error(path.string(),
                     std::string("not a readable JPEG image: ") + tjGetErrorStr2(tj.h));
  return out;
}

}  // namespace

cv::Mat decode_image(const std::vector<unsigned char>& bytes, bool gray,
                     const std::filesystem::path& path) {
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 8 && std::equal(kPng, kPng + 8, bytes.begin()))
    return decode_png(bytes, gray, path);
  if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
    return decode_jpeg(bytes, gray, path);
  throw file_error(path.string(), "not an image Suiboku reads (PNG or JPEG)");
}

namespace {

cv::Mat read_image(const std::filesystem::path& path, bool gray) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path.string(), "cannot be opened for reading");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  return decode_image(bytes, gray, path);
}

}  // namespace

void write_png(const std::filesystem::path& path, const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U || image.channels() == 2 || image.channels() > 4)
    throw file_error(path.string(), "cannot encode the image as PNG (8-bit gray, BGR or BGRA)");
  const cv::Mat m = image.isContinuous() ? image : image.clone();
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(m.cols);
  png.height = static_cast<png_uint_32>(m.rows);
  png.format = m.channels() == 1   ? PNG_FORMAT_GRAY
               : m.channels() == 3 ? PNG_FORMAT_BGR
                                   : PNG_FORMAT_BGRA;
  png_alloc_size_t size = 0;
  const auto stride = static_cast<png_int_32>(m.step[0] / m.elemSize1());
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, m.data, stride, nullptr))
    throw file_error(path.string(), std::string("cannot encode the image as PNG: ") + png.message);
  std::vector<unsigned char> bytes(size);
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, m.data, stride, nullptr))
    throw file_error(path.string(), std::string("cannot encode the image as PNG: ") + png.message);
  write_bytes(path, bytes.data(), size);
}

void write_jpeg(const std::filesystem::path& path, const cv::Mat& image, int quality) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw file_error(path.string(), "cannot encode the image as JPEG (8-bit gray or BGR)");
  const TjHandle tj{tjInitCompress()};
  if (!tj.h) throw file_error(path.string(), "cannot start the JPEG encoder");
  unsigned char* out = nullptr;
  unsigned long size = 0;
  const bool gray = image.channels() == 1;
  const int ok = tjCompress2(tj.h, image.data, image.cols, static_cast<int>(image.step[0]),
                             image.rows, gray ? TJPF_GRAY : TJPF_BGR, &out, &size,
                             gray ? TJSAMP_GRAY : TJSAMP_420, std::clamp(quality, 1, 100), 0);
  const std::unique_ptr<unsigned char, void (*)(unsigned char*)> owned(out, tjFree);
  if (ok != 0)
    throw file_error(path.string(),
                     std::string("cannot encode the image as JPEG: ") + tjGetErrorStr2(tj.h));
  write_bytes(path, out, size);
}

cv::Mat read_gray_image(const std::filesystem::path& path) {
  return read_image(path, true);
}

cv::Mat read_color_image(const std::filesystem::path& path) {
  return read_image(path, false);
}

}  // namespace suiboku
