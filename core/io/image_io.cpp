#include "core/io/image_io.hpp"

#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/io/atomic_file.hpp"

namespace suiboku {

void write_png(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (image.empty() || !cv::imencode(".png", image, bytes))
    throw file_error(path.string(), "cannot encode the image as PNG");
  write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void write_jpeg(const std::filesystem::path& path, const cv::Mat& image, int quality) {
  std::vector<unsigned char> bytes;
  if (image.empty() || !cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, quality}))
    throw file_error(path.string(), "cannot encode the image as JPEG");
  write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

namespace {

cv::Mat read_image(const std::filesystem::path& path, int flags) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path.string(), "cannot be opened for reading");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  cv::Mat image = bytes.empty() ? cv::Mat() : cv::imdecode(bytes, flags);
  if (image.empty()) throw file_error(path.string(), "not an image OpenCV can read");
  return image;
}

}  // namespace

cv::Mat read_gray_image(const std::filesystem::path& path) {
  return read_image(path, cv::IMREAD_GRAYSCALE);
}

cv::Mat read_color_image(const std::filesystem::path& path) {
  return read_image(path, cv::IMREAD_COLOR);
}

}  // namespace suiboku
