#include "core/io/image_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/base/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

TEST(ImageIo, APngRoundTripsExactly) {
  const test::TempDir dir;
  cv::Mat gray(7, 5, CV_8UC1);
  for (int i = 0; i < gray.rows * gray.cols; ++i) gray.data[i] = static_cast<uchar>(i * 7);
  const auto path = dir.file("g.png");
  write_png(path, gray);
  const cv::Mat back = read_gray_image(path);
  ASSERT_EQ(back.size(), gray.size());
  EXPECT_EQ(cv::countNonZero(back != gray), 0);
  // The file is a PNG: its signature, read here without OpenCV.
  const std::string bytes = test::read_text(path);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST(ImageIo, BadPathsAndNonImagesAreErrorsNamingTheFile) {
  const test::TempDir dir;
  const auto not_image = dir.write("fake.png", "not a png at all");
  for (const auto& path : {not_image, dir.file("missing.png")}) {
    try {
      read_gray_image(path);
      FAIL() << "no error for " << path;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  }
  const auto unwritable = dir.file("no/such/folder/out.png");
  EXPECT_THROW(write_png(unwritable, cv::Mat(2, 2, CV_8UC1, cv::Scalar(0))), Error);
  EXPECT_FALSE(std::filesystem::exists(unwritable));
}

namespace {

cv::Mat pattern(int rows, int cols, int type) {
  cv::Mat m(rows, cols, type);
  cv::randu(m, 0, 256);
  return m;
}

}  // namespace

// The readers are libpng and TurboJPEG (core/io/image_io.cpp); OpenCV's imgcodecs, linked only
// into the tests, is the other route they are checked against.
TEST(ImageIo, PngsAgreeWithOpenCvsCodecsBothWays) {
  const test::TempDir dir;
  cv::setRNGSeed(3);
  const cv::Mat gray = pattern(31, 17, CV_8UC1), bgr = pattern(23, 29, CV_8UC3),
                bgra = pattern(11, 13, CV_8UC4);
  // Ours written, OpenCV read back: exact.
  write_png(dir.file("bgr.png"), bgr);
  EXPECT_EQ(
      cv::norm(cv::imread(dir.file("bgr.png").string(), cv::IMREAD_UNCHANGED), bgr, cv::NORM_INF),
      0.0);
  write_png(dir.file("bgra.png"), bgra);
  EXPECT_EQ(
      cv::norm(cv::imread(dir.file("bgra.png").string(), cv::IMREAD_UNCHANGED), bgra, cv::NORM_INF),
      0.0);
  // OpenCV written, ours read: colour as imread gives it, gray by OpenCV's weights (cvtColor),
  // alpha dropped.
  for (const auto& [name, m] : {std::pair{"g.png", gray}, {"c.png", bgr}, {"a.png", bgra}}) {
    const std::string p = dir.file(name).string();
    ASSERT_TRUE(cv::imwrite(p, m));
    EXPECT_EQ(cv::norm(read_color_image(p), cv::imread(p, cv::IMREAD_COLOR), cv::NORM_INF), 0.0)
        << name;
    // imread converts a colour PNG to gray inside libpng, with its own rounding: one level apart.
    EXPECT_LE(cv::norm(read_gray_image(p), cv::imread(p, cv::IMREAD_GRAYSCALE), cv::NORM_INF),
              std::string(name) == "g.png" ? 0.0 : 1.0)
        << name;
  }
}

TEST(ImageIo, JpegsDecodeAsOpenCvDecodesThem) {
  const test::TempDir dir;
  cv::Mat photo(120, 160, CV_8UC3);
  for (int y = 0; y < photo.rows; ++y)
    for (int x = 0; x < photo.cols; ++x)
      photo.at<cv::Vec3b>(y, x) = {static_cast<uchar>(x), static_cast<uchar>(y * 2),
                                   static_cast<uchar>((x + y) % 256)};
  const auto ours = dir.file("ours.jpg");
  write_jpeg(ours, photo, 90);
  const std::string bytes = test::read_text(ours);
  EXPECT_EQ(bytes.substr(0, 3), std::string("\xFF\xD8\xFF", 3));
  // Lossy, but close to what was written (a gradient at quality 90).
  EXPECT_LT(cv::norm(read_color_image(ours), photo, cv::NORM_L1) / photo.total() / 3, 3.0);
  const auto theirs = dir.file("theirs.jpg");
  ASSERT_TRUE(cv::imwrite(theirs.string(), photo, {cv::IMWRITE_JPEG_QUALITY, 80}));
  for (const auto& p : {ours, theirs}) {
    EXPECT_LE(cv::norm(read_color_image(p), cv::imread(p.string(), cv::IMREAD_COLOR), cv::NORM_INF),
              1.0)
        << p;
    EXPECT_LE(
        cv::norm(read_gray_image(p), cv::imread(p.string(), cv::IMREAD_GRAYSCALE), cv::NORM_INF),
        1.0)
        << p;
  }
}

TEST(ImageIo, HostileImagesAreRefusedByName) {
  const test::TempDir dir;
  cv::Mat m(40, 40, CV_8UC3, cv::Scalar(10, 200, 30));
  write_png(dir.file("ok.png"), m);
  write_jpeg(dir.file("ok.jpg"), m);
  const std::string png = test::read_text(dir.file("ok.png"));
  const std::string jpg = test::read_text(dir.file("ok.jpg"));
  std::string huge = png;  // IHDR's width and height (bytes 16–23) set to 60000 × 60000
  for (int i : {16, 20}) {
    huge[i] = 0;
    huge[i + 1] = 0;
    huge[i + 2] = static_cast<char>(0xEA);
    huge[i + 3] = 0x60;
  }
  const std::vector<std::pair<std::string, std::string>> cases{
      {"truncated.png", png.substr(0, png.size() / 2)},
      {"header.png", png.substr(0, 12)},
      {"huge.png", huge},
      {"truncated.jpg", jpg.substr(0, 40)},
      {"text.jpg", "\xFF\xD8\xFF garbage"},
      {"bitmap.bmp", "BM\x36\x00\x00\x00"}};
  for (const auto& [name, content] : cases) {
    const auto p = dir.write(name, content);
    for (const bool gray : {false, true}) {
      try {
        gray ? read_gray_image(p) : read_color_image(p);
        FAIL() << name << " was read";
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      }
    }
  }
  EXPECT_THROW(write_png(dir.file("f.png"), cv::Mat(3, 3, CV_32FC1, cv::Scalar(0.5))), Error);
  EXPECT_THROW(write_jpeg(dir.file("f.jpg"), cv::Mat(3, 3, CV_8UC4, cv::Scalar(0))), Error);
}
