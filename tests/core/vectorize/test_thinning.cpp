#include "core/vectorize/thinning.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "core/base/error.hpp"

using namespace suiboku;

namespace {

cv::Mat blank(int rows, int cols) {
  return cv::Mat(rows, cols, CV_8UC1, cv::Scalar(0));
}

// The pixels that are on, as (column, row), row by row.
std::vector<cv::Point> on_pixels(const cv::Mat& m) {
  std::vector<cv::Point> out;
  cv::findNonZero(m, out);
  return out;
}

// OpenCV's own Zhang–Suen, the reference the header promises to match.
cv::Mat opencv_thinning(const cv::Mat& ink) {
  cv::Mat reference;
  cv::ximgproc::thinning(ink, reference, cv::ximgproc::THINNING_ZHANGSUEN);
  return reference;
}

}  // namespace

TEST(Thinning, AgreesWithOpenCvPixelForPixel) {
  cv::Mat img(512, 512, CV_8UC1, cv::Scalar(255));
  cv::rectangle(img, {60, 60}, {300, 250}, 0, 5);
  cv::circle(img, {360, 330}, 110, 0, 7, cv::LINE_AA);
  cv::line(img, {20, 480}, {490, 400}, 0, 4, cv::LINE_AA);
  cv::ellipse(img, {200, 380}, {120, 40}, 25, 0, 300, 0, 3);
  const cv::Mat ink = img < 128;
  const cv::Mat ours = thin_zhang_suen(ink);
  EXPECT_EQ(cv::countNonZero(ours != opencv_thinning(ink)), 0);
  EXPECT_GT(cv::countNonZero(ours), 1500);
  EXPECT_LT(cv::countNonZero(ours), cv::countNonZero(ink) / 2);
  // Thinning keeps every stroke in one piece: as many 8-connected pieces as the ink had.
  cv::Mat labels;
  EXPECT_EQ(cv::connectedComponents(ours, labels, 8), cv::connectedComponents(ink, labels, 8));
  // A skeleton is its own skeleton.
  EXPECT_EQ(cv::countNonZero(thin_zhang_suen(ours) != ours), 0);
}

TEST(Thinning, SmallShapesThinToTheirMiddle) {
  // A bar three pixels high (rows 4–6, columns 3–16) becomes its middle row; Zhang–Suen's
  // south-east pass eats one pixel more at the left end than at the right (columns 4–14).
  cv::Mat bar = blank(11, 20);
  bar(cv::Rect(3, 4, 14, 3)).setTo(255);
  std::vector<cv::Point> middle;
  for (int x = 4; x <= 14; ++x) middle.emplace_back(x, 5);
  EXPECT_EQ(on_pixels(thin_zhang_suen(bar)), middle);
  // A 5 × 5 block becomes its centre pixel.
  cv::Mat block = blank(9, 9);
  block(cv::Rect(2, 2, 5, 5)).setTo(255);
  EXPECT_EQ(on_pixels(thin_zhang_suen(block)), (std::vector<cv::Point>{{4, 4}}));
  for (const cv::Mat* m : {&bar, &block})
    EXPECT_EQ(cv::countNonZero(thin_zhang_suen(*m) != opencv_thinning(*m)), 0);
}

TEST(Thinning, ThinLinesAndLonePixelsStayAsTheyAre) {
  cv::Mat thin = blank(20, 20);
  cv::line(thin, {2, 3}, {17, 3}, 255, 1);   // horizontal, one pixel wide
  cv::line(thin, {2, 6}, {12, 16}, 255, 1);  // diagonal, 8-connected
  thin.at<uchar>(15, 17) = 255;              // a lone pixel
  EXPECT_EQ(cv::countNonZero(thin_zhang_suen(thin) != thin), 0);
}

TEST(Thinning, OutputIsBinaryInsideTheInkAndTheInputIsUntouched) {
  cv::Mat ink = blank(40, 40);
  cv::circle(ink, {20, 20}, 12, 7, 5);  // any non-zero value is ink
  const cv::Mat copy = ink.clone();
  const cv::Mat out = thin_zhang_suen(ink);
  EXPECT_EQ(out.type(), CV_8UC1);
  EXPECT_EQ(cv::countNonZero((out != 0) & (out != 255)), 0);
  EXPECT_EQ(cv::countNonZero(out & (ink == 0)), 0);  // nothing drawn outside the ink
  EXPECT_GT(cv::countNonZero(out), 0);
  EXPECT_EQ(cv::countNonZero(ink != copy), 0);
}

TEST(Thinning, BorderPixelsAreLeftAndTinyOrWrongImagesHandled) {
  // All ink: the border rows and columns are never thinned (and the inside cannot be either).
  const cv::Mat full(8, 8, CV_8UC1, cv::Scalar(255));
  EXPECT_EQ(cv::countNonZero(thin_zhang_suen(full)), 64);
  // Smaller than 3 × 3: nothing can be removed, the ink comes back as 255.
  const cv::Mat tiny(2, 5, CV_8UC1, cv::Scalar(3));
  EXPECT_EQ(cv::countNonZero(thin_zhang_suen(tiny) == 255), 10);
  EXPECT_THROW(thin_zhang_suen(cv::Mat(10, 10, CV_32FC1, cv::Scalar(1))), Error);
  EXPECT_THROW(thin_zhang_suen(cv::Mat(10, 10, CV_8UC3)), Error);
}
