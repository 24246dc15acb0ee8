#include "core/io/image_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>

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
