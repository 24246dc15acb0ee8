#include "core/figures/calibration_plots.hpp"

#include <gtest/gtest.h>

using namespace suiboku;

namespace {

// The centroid of the pixels drawn in exactly one colour (the dots' centres are never blended).
cv::Point2d centroid_of(const cv::Mat& img, const cv::Vec3b& colour, int* count = nullptr) {
  cv::Point2d sum(0, 0);
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      if (img.at<cv::Vec3b>(y, x) == colour) {
        sum += cv::Point2d(x, y);
        ++n;
      }
  if (count) *count = n;
  return n ? sum / n : cv::Point2d(-1, -1);
}

// One stroke that moves between plots, and two that pin the axes' scale (which fits the largest).
SheetMeasurement one_stroke(double width_mm, double descent_mm) {
  SheetMeasurement m;
  m.strokes = {{descent_mm, width_mm, {}}, {1.0, 1.0, {}}, {14.0, 14.0, {}}};
  m.fit = {1.0, 0.0, 1.0};
  m.lags = {{descent_mm, width_mm, 2.0, "+u"}, {1.0, 1.0, 0.5, "-u"}, {14.0, 14.0, 3.0, "+v"}};
  m.lag = {0.5, 0.2, 0.1};
  return m;
}

const cv::Vec3b kDot(30, 30, 30);

}  // namespace

TEST(CalibrationPlots, TheFitPlotPutsAWiderStrokeRightAndADeeperOneHigher) {
  const cv::Mat narrow = fit_plot(one_stroke(6.0, 6.0), {800, 600});
  ASSERT_EQ(narrow.type(), CV_8UC3);
  ASSERT_EQ(narrow.size(), cv::Size(800, 600));
  int dots = 0;
  const cv::Point2d a = centroid_of(narrow, kDot, &dots);
  EXPECT_GT(dots, 20);
  const cv::Point2d wider = centroid_of(fit_plot(one_stroke(9.0, 6.0), {800, 600}), kDot);
  const cv::Point2d deeper = centroid_of(fit_plot(one_stroke(6.0, 9.0), {800, 600}), kDot);
  EXPECT_GT(wider.x, a.x + 20);   // image x grows with the width
  EXPECT_LT(deeper.y, a.y - 20);  // image y shrinks as the descent grows
}

TEST(CalibrationPlots, TheLagPlotPutsADeeperStrokeRight) {
  const cv::Mat img = lag_plot(one_stroke(6.0, 6.0), {640, 480});
  ASSERT_EQ(img.size(), cv::Size(640, 480));
  const cv::Point2d a = centroid_of(img, kDot);
  const cv::Point2d deeper = centroid_of(lag_plot(one_stroke(6.0, 9.0), {640, 480}), kDot);
  EXPECT_GT(deeper.x, a.x + 10);
}

TEST(CalibrationPlots, TheMarksOverlayCirclesTheMarksAndLeavesTheRestOfThePhoto) {
  const cv::Mat photo(400, 600, CV_8UC1, cv::Scalar(200));
  SheetMeasurement m;
  m.sheet_to_photo = cv::Matx33d(2, 0, 50, 0, 2, 50, 0, 0, 1);  // 2 px per mm, 50 px in
  m.marks = {{"top left", {100.0, 100.0}, 3.0, 0.0}};
  CalibrationSheet sheet;
  sheet.width_mm = 200;
  sheet.height_mm = 100;
  const cv::Mat img = marks_overlay(photo, m, sheet);
  ASSERT_EQ(img.type(), CV_8UC3);
  ASSERT_EQ(img.size(), photo.size());
  // The red circle round the mark, radius 3 mm · 2 px + 6 px = 12 px.
  int red = 0;
  for (int dx = -14; dx <= 14; ++dx)
    for (int dy = -14; dy <= 14; ++dy) {
      const cv::Vec3b p = img.at<cv::Vec3b>(100 + dy, 100 + dx);
      if (p[2] > 200 && p[0] < 80 && p[1] < 80) ++red;
    }
  EXPECT_GT(red, 30);
  // Far from the marks and the outline the photo is untouched (grey turned to BGR).
  EXPECT_EQ(img.at<cv::Vec3b>(300, 500), cv::Vec3b(200, 200, 200));
  // The sheet's outline in green along its top edge (photo y = 50).
  EXPECT_GT(img.at<cv::Vec3b>(50, 300)[1], 150);
  EXPECT_LT(img.at<cv::Vec3b>(50, 300)[2], 100);
}
