#include "core/figures/calibration_plots.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace suiboku {

cv::Mat fit_plot(const SheetMeasurement& m, cv::Size size) {
  cv::Mat img(size, CV_8UC3, cv::Scalar(255, 255, 255));
  double max_t = 1.0, max_d = 1.0;
  for (const StrokeMeasure& s : m.strokes) {
    max_t = std::max(max_t, s.width_mm);
    max_d = std::max(max_d, s.descent_mm);
  }
  max_t = std::ceil(max_t * 1.15);
  max_d = std::ceil(max_d * 1.15);
  const int l = 80, r = 30, t = 50, b = 60;
  const auto at = [&](double width, double descent) {
    return cv::Point(static_cast<int>(l + width / max_t * (size.width - l - r)),
                     static_cast<int>(size.height - b - descent / max_d * (size.height - t - b)));
  };
  const cv::Scalar axis(60, 60, 60), line(40, 40, 200), table(0, 150, 230), dot(30, 30, 30);
  cv::line(img, at(0, 0), at(max_t, 0), axis, 1, cv::LINE_AA);
  cv::line(img, at(0, 0), at(0, max_d), axis, 1, cv::LINE_AA);
  for (int k = 0; k <= static_cast<int>(max_t); k += 2) {
    cv::line(img, at(k, 0), at(k, 0) + cv::Point(0, 5), axis);
    cv::putText(img, std::to_string(k), at(k, 0) + cv::Point(-6, 22), cv::FONT_HERSHEY_SIMPLEX,
                0.45, axis, 1, cv::LINE_AA);
  }
  for (int k = 0; k <= static_cast<int>(max_d); k += 2) {
    cv::line(img, at(0, k), at(0, k) - cv::Point(5, 0), axis);
    cv::putText(img, std::to_string(k), at(0, k) + cv::Point(-30, 5), cv::FONT_HERSHEY_SIMPLEX,
                0.45, axis, 1, cv::LINE_AA);
  }
  cv::putText(img, "stroke width t (mm)", {size.width / 2 - 80, size.height - 15},
              cv::FONT_HERSHEY_SIMPLEX, 0.55, axis, 1, cv::LINE_AA);
  cv::putText(img, "descent h - h_tip (mm)", {10, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.55, axis, 1,
              cv::LINE_AA);
  const double t0 = std::max(0.0, -m.fit.b / m.fit.w);
  cv::line(img, at(t0, m.fit.descent_for(t0)), at(max_t, m.fit.descent_for(max_t)), line, 2,
           cv::LINE_AA);
  for (std::size_t i = 1; i < m.monotone.size(); ++i)
    cv::line(img, at(m.monotone[i - 1].width_mm, m.monotone[i - 1].descent_mm),
             at(m.monotone[i].width_mm, m.monotone[i].descent_mm), table, 1, cv::LINE_AA);
  for (const StrokeMeasure& s : m.strokes)
    cv::circle(img, at(s.width_mm, s.descent_mm), 5, dot, cv::FILLED, cv::LINE_AA);
  std::ostringstream text;
  text.precision(3);
  text << std::fixed << "w = " << m.fit.w << "   b = " << m.fit.b << "   R^2 = " << m.fit.r2;
  cv::putText(img, text.str(), {l + 20, t + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.6, line, 1,
              cv::LINE_AA);
  cv::putText(img, "monotone table", {l + 20, t + 35}, cv::FONT_HERSHEY_SIMPLEX, 0.5, table, 1,
              cv::LINE_AA);
  return img;
}

cv::Mat lag_plot(const SheetMeasurement& m, cv::Size size) {
  cv::Mat img(size, CV_8UC3, cv::Scalar(255, 255, 255));
  double max_l = 1.0, max_d = 1.0;
  for (const LagMeasure& l : m.lags) {
    max_l = std::max(max_l, l.lag_mm);
    max_d = std::max(max_d, l.descent_mm);
  }
  max_l = std::ceil(max_l * 1.25);
  max_d = std::ceil(max_d * 1.15);
  const int l = 80, r = 30, t = 50, b = 60;
  const auto at = [&](double descent, double lag) {
    return cv::Point(static_cast<int>(l + descent / max_d * (size.width - l - r)),
                     static_cast<int>(size.height - b - lag / max_l * (size.height - t - b)));
  };
  const cv::Scalar axis(60, 60, 60), line(40, 40, 200), dot(30, 30, 30);
  cv::line(img, at(0, 0), at(max_d, 0), axis, 1, cv::LINE_AA);
  cv::line(img, at(0, 0), at(0, max_l), axis, 1, cv::LINE_AA);
  for (int k = 0; k <= static_cast<int>(max_d); k += 2)
    cv::putText(img, std::to_string(k), at(k, 0) + cv::Point(-6, 22), cv::FONT_HERSHEY_SIMPLEX,
                0.45, axis, 1, cv::LINE_AA);
  for (int k = 0; k <= static_cast<int>(max_l); ++k)
    cv::putText(img, std::to_string(k), at(0, k) + cv::Point(-30, 5), cv::FONT_HERSHEY_SIMPLEX,
                0.45, axis, 1, cv::LINE_AA);
  cv::putText(img, "descent h - h_tip (mm)", {size.width / 2 - 80, size.height - 15},
              cv::FONT_HERSHEY_SIMPLEX, 0.55, axis, 1, cv::LINE_AA);
  cv::putText(img, "lag of the contact behind the handle (mm)", {10, 30}, cv::FONT_HERSHEY_SIMPLEX,
              0.55, axis, 1, cv::LINE_AA);
  cv::line(img, at(0, m.lag.lag_mm), at(max_d, m.lag.lag_mm + m.lag.lag_per_mm * max_d), line, 2,
           cv::LINE_AA);
  for (const LagMeasure& s : m.lags)
    cv::circle(img, at(s.descent_mm, s.lag_mm), 5, dot, cv::FILLED, cv::LINE_AA);
  std::ostringstream text;
  text.precision(3);
  text << std::fixed << "lag = " << m.lag.lag_mm << " + " << m.lag.lag_per_mm << " d   rms "
       << m.lag.rms_mm << " mm   relax ratio " << m.lag.relax_ratio;
  cv::putText(img, text.str(), {l + 20, t + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.6, line, 1,
              cv::LINE_AA);
  return img;
}

cv::Mat marks_overlay(const cv::Mat& photo, const SheetMeasurement& m,
                      const CalibrationSheet& sheet) {
  cv::Mat img;
  if (photo.channels() == 1)
    cv::cvtColor(photo, img, cv::COLOR_GRAY2BGR);
  else
    img = photo.clone();
  const auto to_photo = [&](double u, double v) {
    const cv::Vec3d q = m.sheet_to_photo * cv::Vec3d(u, v, 1.0);
    return cv::Point(static_cast<int>(q[0] / q[2]), static_cast<int>(q[1] / q[2]));
  };
  const double w = sheet.width_mm, h = sheet.height_mm;
  const std::vector<cv::Point> outline{to_photo(0, 0), to_photo(w, 0), to_photo(w, h),
                                       to_photo(0, h)};
  cv::polylines(img, outline, true, cv::Scalar(0, 200, 0), 2, cv::LINE_AA);
  const double px_per_mm = cv::norm(to_photo(w, 0) - to_photo(0, 0)) / w;
  for (const FoundMark& f : m.marks) {
    cv::circle(img, f.photo_px, static_cast<int>(f.radius_mm * px_per_mm) + 6,
               cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
    cv::putText(img, f.name, cv::Point(f.photo_px) + cv::Point(12, -12), cv::FONT_HERSHEY_SIMPLEX,
                0.8, cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
  }
  for (const StrokeMeasure& s : m.strokes)
    cv::drawMarker(img, to_photo(s.widest_mm.x, s.widest_mm.y), cv::Scalar(255, 80, 0),
                   cv::MARKER_CROSS, 16, 2);
  return img;
}

}  // namespace suiboku
