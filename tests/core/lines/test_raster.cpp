#include "core/lines/raster.hpp"

#include <gtest/gtest.h>

using namespace suiboku;

TEST(Raster, SegmentHasItsWidthAndOpacity) {
  cv::Mat img(64, 64, CV_8UC1, cv::Scalar(255));
  draw_segment(img, {10.0f, 32.0f}, {54.0f, 32.0f}, 4.0f, 1.0f, 1.0f);
  // Pixel centres at y = 31.5 and 32.5 are 0.5 px from the line: fully inked.
  EXPECT_EQ(img.at<unsigned char>(31, 30), 0);
  EXPECT_EQ(img.at<unsigned char>(32, 30), 0);
  EXPECT_EQ(img.at<unsigned char>(30, 30), 0);  // 1.5 px: inside half-width 2
  EXPECT_EQ(img.at<unsigned char>(33, 30), 0);
  EXPECT_EQ(img.at<unsigned char>(35, 30), 255);  // 3.5 px away
  EXPECT_EQ(img.at<unsigned char>(32, 5), 255);   // beyond the end cap
  // Half strength gives half ink.
  cv::Mat half(64, 64, CV_8UC1, cv::Scalar(255));
  draw_segment(half, {10.0f, 32.0f}, {54.0f, 32.0f}, 4.0f, 0.5f, 0.5f);
  EXPECT_NEAR(half.at<unsigned char>(32, 30), 128, 1);
}

TEST(Raster, HiddenPiecesAreDrawnOnlyWhenAsked) {
  LineSet lines;
  Polyline p;
  p.image = {{5.0f, 10.0f}, {25.0f, 10.0f}};
  p.points = {{0, 0, 0}, {1, 0, 0}};
  p.strength = {1.0f, 1.0f};
  p.visible = false;
  lines.polylines.push_back(p);
  EXPECT_EQ(cv::countNonZero(render_lines(lines, 32, 32) != 255), 0);
  RasterOptions opt;
  opt.draw_hidden = true;
  const cv::Mat img = render_lines(lines, 32, 32, opt);
  EXPECT_GT(cv::countNonZero(img != 255), 10);
  EXPECT_GT(img.at<unsigned char>(10, 15), 150);  // light grey, not black
}

TEST(Raster, OverlappingSegmentsDoNotDarkenBeyondTheirInk) {
  cv::Mat img(32, 32, CV_8UC1, cv::Scalar(255));
  draw_segment(img, {4.0f, 16.0f}, {16.0f, 16.0f}, 3.0f, 0.5f, 0.5f);
  draw_segment(img, {16.0f, 16.0f}, {28.0f, 16.0f}, 3.0f, 0.5f, 0.5f);
  EXPECT_NEAR(img.at<unsigned char>(16, 16), 128, 1);  // the joint
}
