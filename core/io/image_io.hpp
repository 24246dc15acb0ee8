// PNG and JPEG images in and out (libpng's simplified API, TurboJPEG); other formats are refused.
// Writes are atomic (core/io/atomic_file.hpp); reads refuse images over 2^28 pixels.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

namespace suiboku {

// Throws Error naming the file when the image cannot be encoded or written.
void write_png(const std::filesystem::path& path, const cv::Mat& image);
// JPEG at `quality` (0–100), as a phone stores a photo.
void write_jpeg(const std::filesystem::path& path, const cv::Mat& image, int quality = 85);
// Reads an 8-bit BGR image (a photo); throws Error naming the file when it is not one.
cv::Mat read_color_image(const std::filesystem::path& path);
// Reads an 8-bit grayscale image; throws Error naming the file when it is missing or not an image.
cv::Mat read_gray_image(const std::filesystem::path& path);
// A PNG or JPEG file's bytes decoded (8-bit gray or BGR); throws Error naming `source`.
cv::Mat decode_image(const std::vector<unsigned char>& bytes, bool gray,
                     const std::filesystem::path& source);

}  // namespace suiboku
