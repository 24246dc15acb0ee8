#include "core/ink/phone_photo.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/base/error.hpp"

namespace suiboku {
namespace {

constexpr double kDegree = M_PI / 180.0;

// Rodrigues' rotation by `angle` about the unit `axis`.
cv::Matx33d rotation(const cv::Vec3d& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  return {t * x * x + c,     t * x * y - s * z, t * x * z + s * y, t * x * y + s * z, t * y * y + c,
          t * y * z - s * x, t * x * z - s * y, t * y * z + s * x, t * z * z + c};
}

// The sheet's corners (centred, in paper pixels) seen by the camera at `distance`.
std::vector<cv::Point2f> project(const std::vector<cv::Point3d>& corners, const cv::Matx33d& r,
                                 double distance, double f, const cv::Size& size) {
  std::vector<cv::Point2f> out;
  for (const cv::Point3d& p : corners) {
    const cv::Vec3d c = r * cv::Vec3d(p.x, p.y, p.z) + cv::Vec3d(0, 0, distance);
    out.emplace_back(static_cast<float>(f * c[0] / c[2] + 0.5 * size.width),
                     static_cast<float>(f * c[1] / c[2] + 0.5 * size.height));
  }
  return out;
}

cv::Matx33d paper_to_photo(const cv::Size& paper, const PhonePhotoOptions& o) {
  const double w = paper.width, h = paper.height;
  const std::vector<cv::Point3d> corners{
      {-w / 2, -h / 2, 0}, {w / 2, -h / 2, 0}, {w / 2, h / 2, 0}, {-w / 2, h / 2, 0}};
  const double axis = o.tilt_axis_deg * kDegree;
  const cv::Matx33d r = rotation({0, 0, 1}, o.roll_deg * kDegree) *
                        rotation({std::cos(axis), std::sin(axis), 0}, o.tilt_deg * kDegree);
  const double f = 0.5 * o.size.width / std::tan(0.5 * o.fov_deg * kDegree);
  double distance = f * std::max(w / (o.fill * o.size.width), h / (o.fill * o.size.height));
  std::vector<cv::Point2f> seen;
  for (int k = 0; k < 100; ++k, distance *= 1.02) {  // back off until the sheet is in the frame
    seen = project(corners, r, distance, f, o.size);
    const cv::Rect2f box = cv::boundingRect(seen);
    if (box.width <= o.fill * o.size.width && box.height <= o.fill * o.size.height) break;
  }
  const std::vector<cv::Point2f> flat{{0, 0},
                                      {static_cast<float>(w), 0},
                                      {static_cast<float>(w), static_cast<float>(h)},
                                      {0, static_cast<float>(h)}};
  return cv::Matx33d(cv::getPerspectiveTransform(flat, seen));
}

// Light falling off across the frame and towards its corners.
cv::Mat light_field(const PhonePhotoOptions& o) {
  cv::Mat gain(o.size, CV_32F);
  const double dx = std::cos(o.light_direction_deg * kDegree),
               dy = std::sin(o.light_direction_deg * kDegree);
  for (int y = 0; y < gain.rows; ++y) {
    float* row = gain.ptr<float>(y);
    const double v = 2.0 * y / gain.rows - 1.0;
    for (int x = 0; x < gain.cols; ++x) {
      const double u = 2.0 * x / gain.cols - 1.0;
      const double along = 0.5 + 0.25 * (u * dx + v * dy);  // 0 … 1 across the frame
      row[x] =
          static_cast<float>(1.0 - o.light_gradient * along - o.vignette * 0.5 * (u * u + v * v));
    }
  }
  return gain;
}

}  // namespace

PhonePhoto phone_photo(const cv::Mat& paper, const PhonePhotoOptions& o) {
  if (paper.empty() || paper.type() != CV_8UC3) throw Error("phone_photo: needs a BGR image");
  if (!(o.tilt_deg >= 0.0 && o.tilt_deg < 80.0) || !(o.fill > 0.05 && o.fill <= 1.0))
    throw Error("phone_photo: the tilt must lie in [0, 80)° and the fill in (0.05, 1]");
  PhonePhoto out;
  out.paper_to_photo = paper_to_photo(paper.size(), o);
  cv::Mat seen;
  cv::warpPerspective(paper, seen, cv::Mat(out.paper_to_photo), o.size, cv::INTER_AREA,
                      cv::BORDER_CONSTANT,
                      cv::Scalar(o.table_bgr[0], o.table_bgr[1], o.table_bgr[2]));
  cv::Mat f;
  seen.convertTo(f, CV_32FC3);
  const cv::Mat gain = light_field(o);
  cv::Mat gain3;
  cv::merge(std::vector<cv::Mat>{gain, gain, gain}, gain3);
  f = f.mul(gain3);
  if (o.blur_px > 0.0) cv::GaussianBlur(f, f, cv::Size(), o.blur_px);
  if (o.noise > 0.0) {
    cv::Mat n(f.size(), CV_32FC3);
    cv::RNG rng(o.seed);
    rng.fill(n, cv::RNG::NORMAL, cv::Scalar::all(0.0), cv::Scalar::all(o.noise));
    f += n;
  }
  f.convertTo(out.image, CV_8UC3);  // saturating
  return out;
}

}  // namespace suiboku
