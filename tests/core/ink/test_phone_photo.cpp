#include "core/ink/phone_photo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

using namespace suiboku;

namespace {

cv::Point2d apply(const cv::Matx33d& h, cv::Point2d p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

cv::Mat sheet_with_a_dot() {
  cv::Mat paper(1000, 1200, CV_8UC3, cv::Scalar(228, 240, 246));
  cv::circle(paper, {300, 700}, 30, cv::Scalar(25, 20, 20), cv::FILLED);
  return paper;
}

}  // namespace

TEST(PhonePhoto, SeesTheSheetThroughATiltedPinholeCamera) {
  const cv::Mat paper = sheet_with_a_dot();
  PhonePhotoOptions o;
  o.tilt_deg = 20.0;
  const PhonePhoto photo = phone_photo(paper, o);
  ASSERT_EQ(photo.image.size(), o.size);
  // The dot is where the homography puts it, dark; the table round the sheet is the table.
  const cv::Point2d dot = apply(photo.paper_to_photo, {300, 700});
  cv::Mat gray;
  cv::cvtColor(photo.image, gray, cv::COLOR_BGR2GRAY);
  EXPECT_LT(gray.at<std::uint8_t>(cv::Point(dot)), 60);
  EXPECT_GT(gray.at<std::uint8_t>(cv::Point(apply(photo.paper_to_photo, {600, 300}))), 150);
  EXPECT_LT(std::abs(gray.at<std::uint8_t>(2, 2) - 80), 25);
  // The sheet fills the frame as asked, and its far edge is shorter than its near one (a
  // perspective, not an affine map).
  std::vector<cv::Point2d> c;
  for (const cv::Point2d p : {cv::Point2d(0, 0), {1200, 0}, {1200, 1000}, {0, 1000}})
    c.push_back(apply(photo.paper_to_photo, p));
  for (const auto& p : c) {
    EXPECT_GE(p.x, 0.0);
    EXPECT_LE(p.x, o.size.width);
    EXPECT_GE(p.y, 0.0);
    EXPECT_LE(p.y, o.size.height);
  }
  const double top = cv::norm(c[1] - c[0]), bottom = cv::norm(c[2] - c[3]);
  EXPECT_GT(std::abs(top - bottom) / std::max(top, bottom), 0.05);
  // Straight above and unrolled: a rectangle of the sheet's aspect.
  o.tilt_deg = 0.0;
  o.roll_deg = 0.0;
  const PhonePhoto flat = phone_photo(paper, o);
  const cv::Point2d a = apply(flat.paper_to_photo, {0, 0}),
                    b = apply(flat.paper_to_photo, {1200, 1000});
  EXPECT_NEAR((b.x - a.x) / (b.y - a.y), 1.2, 1e-3);
}

TEST(PhonePhoto, LightIsUnevenAndNoiseFollowsTheSeed) {
  const cv::Mat paper(1000, 1200, CV_8UC3, cv::Scalar(228, 240, 246));
  PhonePhotoOptions o;
  o.tilt_deg = 0.0;
  o.roll_deg = 0.0;
  o.light_direction_deg = 0.0;  // darker towards the right
  const PhonePhoto p = phone_photo(paper, o);
  cv::Mat gray;
  cv::cvtColor(p.image, gray, cv::COLOR_BGR2GRAY);
  const double left = cv::mean(gray(cv::Rect(500, 650, 100, 200)))[0],
               right = cv::mean(gray(cv::Rect(1400, 650, 100, 200)))[0];
  EXPECT_GT(left - right, 10.0);
  EXPECT_EQ(cv::norm(p.image, phone_photo(paper, o).image, cv::NORM_INF), 0.0);
  o.seed = 2;
  EXPECT_GT(cv::norm(p.image, phone_photo(paper, o).image, cv::NORM_INF), 0.0);
}
