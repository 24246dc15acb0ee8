#include "core/figures/calibration_plots.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>

namespace suiboku {

namespace {

const cv::Scalar kAxis(60, 60, 60), kLine(40, 40, 200), kTable(0, 150, 230), kDot(30, 30, 30);
constexpr int kLeft = 80, kRight = 30, kTop = 50, kBottom = 60;  // the margins, px

void label(cv::Mat& img, const std::string& text, cv::Point at, double scale,
           const cv::Scalar& colour) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

// A plot's frame on a white image: x in [0, max_x] and y in [0, max_y] inside the margins, the
// two axes numbered every x_step and y_step (with tick marks when `ticks`), their titles.
struct PlotFrame {
  cv::Mat img;
  double max_x, max_y;

  cv::Point at(double x, double y) const {
    return cv::Point(
        static_cast<int>(kLeft + x / max_x * (img.cols - kLeft - kRight)),
        static_cast<int>(img.rows - kBottom - y / max_y * (img.rows - kTop - kBottom)));
  }
};

PlotFrame plot_frame(cv::Size size, double max_x, double max_y, int x_step, int y_step, bool ticks,
                     const std::string& x_title, const std::string& y_title) {
  PlotFrame f{cv::Mat(size, CV_8UC3, cv::Scalar(255, 255, 255)), max_x, max_y};
  cv::line(f.img, f.at(0, 0), f.at(max_x, 0), kAxis, 1, cv::LINE_AA);
  cv::line(f.img, f.at(0, 0), f.at(0, max_y), kAxis, 1, cv::LINE_AA);
  for (int k = 0; k <= static_cast<int>(max_x); k += x_step) {
    if (ticks) cv::line(f.img, f.at(k, 0), f.at(k, 0) + cv::Point(0, 5), kAxis);
    label(f.img, std::to_string(k), f.at(k, 0) + cv::Point(-6, 22), 0.45, kAxis);
  }
  for (int k = 0; k <= static_cast<int>(max_y); k += y_step) {
    if (ticks) cv::line(f.img, f.at(0, k), f.at(0, k) - cv::Point(5, 0), kAxis);
    label(f.img, std::to_string(k), f.at(0, k) + cv::Point(-30, 5), 0.45, kAxis);
  }
  label(f.img, x_title, {size.width / 2 - 80, size.height - 15}, 0.55, kAxis);
  label(f.img, y_title, {10, 30}, 0.55, kAxis);
  return f;
}

}  // namespace

cv::Mat fit_plot(const SheetMeasurement& m, cv::Size size) {
  double max_t = 1.0, max_d = 1.0;
  for (const StrokeMeasure& s : m.strokes) {
    max_t = std::max(max_t, s.width_mm);
    max_d = std::max(max_d, s.descent_mm);
  }
  PlotFrame f = plot_frame(size, std::ceil(max_t * 1.15), std::ceil(max_d * 1.15), 2, 2, true,
                           "stroke width t (mm)", "descent h - h_tip (mm)");
  const double t0 = std::max(0.0, -m.fit.b / m.fit.w);
  cv::line(f.img, f.at(t0, m.fit.descent_for(t0)), f.at(f.max_x, m.fit.descent_for(f.max_x)), kLine,
           2, cv::LINE_AA);
  for (std::size_t i = 1; i < m.monotone.size(); ++i)
    cv::line(f.img, f.at(m.monotone[i - 1].width_mm, m.monotone[i - 1].descent_mm),
             f.at(m.monotone[i].width_mm, m.monotone[i].descent_mm), kTable, 1, cv::LINE_AA);
  for (const StrokeMeasure& s : m.strokes)
    cv::circle(f.img, f.at(s.width_mm, s.descent_mm), 5, kDot, cv::FILLED, cv::LINE_AA);
  std::ostringstream text;
  text.precision(3);
  text << std::fixed << "w = " << m.fit.w << "   b = " << m.fit.b << "   R^2 = " << m.fit.r2;
  label(f.img, text.str(), {kLeft + 20, kTop + 10}, 0.6, kLine);
  label(f.img, "monotone table", {kLeft + 20, kTop + 35}, 0.5, kTable);
  return f.img;
}

cv::Mat lag_plot(const SheetMeasurement& m, cv::Size size) {
  double max_l = 1.0, max_d = 1.0;
  for (const LagMeasure& l : m.lags) {
    max_l = std::max(max_l, l.lag_mm);
    max_d = std::max(max_d, l.descent_mm);
  }
  PlotFrame f = plot_frame(size, std::ceil(max_d * 1.15), std::ceil(max_l * 1.25), 2, 1, false,
                           "descent h - h_tip (mm)", "lag of the contact behind the handle (mm)");
  cv::line(f.img, f.at(0, m.lag.lag_mm), f.at(f.max_x, m.lag.lag_mm + m.lag.lag_per_mm * f.max_x),
           kLine, 2, cv::LINE_AA);
  for (const LagMeasure& s : m.lags)
    cv::circle(f.img, f.at(s.descent_mm, s.lag_mm), 5, kDot, cv::FILLED, cv::LINE_AA);
  std::ostringstream text;
  text.precision(3);
  text << std::fixed << "lag = " << m.lag.lag_mm << " + " << m.lag.lag_per_mm << " d   rms "
       << m.lag.rms_mm << " mm   relax ratio " << m.lag.relax_ratio;
  label(f.img, text.str(), {kLeft + 20, kTop + 10}, 0.6, kLine);
  return f.img;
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
