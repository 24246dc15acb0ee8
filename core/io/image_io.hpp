// PNG images in and out. Writes are atomic (core/io/atomic_file.hpp).
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>

namespace suiboku {

// Throws Error naming the file when the image cannot be encoded or written.
void write_png(const std::filesystem::path& path, const cv::Mat& image);
// Reads an 8-bit grayscale image; throws Error naming the file when it is missing or not an image.
cv::Mat read_gray_image(const std::filesystem::path& path);

}  // namespace suiboku
