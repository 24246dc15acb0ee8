// suiboku-figures DIR: the figures of docs/planning.md, drawn with OpenCV from the core code —
//   fit_iterations.png     a noisy stroke, the plain B-spline on its points and the SDM fit after
//                          1, 5 and 15 iterations (paper Fig. 10)
//   calibration_fit.png    the paper's Table I and the fitted descent line with R²
//   velocity_profile.png   the trapezoidal speed profile of one stroke's moves
#include <cmath>
#include <filesystem>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/base/error.hpp"
#include "core/io/image_io.hpp"
#include "core/planning/stroke_fit.hpp"
#include "core/robot/descent_fit.hpp"
#include "core/robot/trapezoid.hpp"

using namespace suiboku;

namespace {

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.5) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
}

void polyline(cv::Mat& img, const std::vector<Eigen::Vector2d>& p, const cv::Scalar& colour,
              double scale, cv::Point2d offset, int width = 2) {
  std::vector<cv::Point> q;
  for (const auto& v : p)
    q.emplace_back(static_cast<int>(std::lround((offset.x + scale * v.x()) * 16)),
                   static_cast<int>(std::lround((offset.y + scale * v.y()) * 16)));
  cv::polylines(img, q, false, colour, width, cv::LINE_AA, 4);
}

void fit_iterations(const std::filesystem::path& dir) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.8);
  Polyline2D shape;
  for (int i = 0; i <= 300; ++i) {
    const double s = i / 300.0;
    const Eigen::Vector2d p(20.0 + 300.0 * s, 150.0 + 30.0 * std::sin(300.0 * s / 15.0));
    const Eigen::Vector2d q = p + Eigen::Vector2d(noise(rng), noise(rng));
    shape.points.emplace_back(static_cast<float>(std::floor(q.x()) + 0.5),
                              static_cast<float>(std::floor(q.y()) + 0.5));
  }
  std::vector<Eigen::Vector2d> pts;
  for (const auto& p : shape.points) pts.push_back(p.cast<double>());
  const int panels = 4;
  const double scale = 2.4;
  cv::Mat img(panels * 200 + 20, 820, CV_8UC3, cv::Scalar(255, 255, 255));
  const int iters[panels] = {0, 1, 5, 15};
  for (int k = 0; k < panels; ++k) {
    StrokeFitOptions o;
    o.iterations = std::max(iters[k], 1);
    const StrokeFit f = fit_stroke(shape, Thickness{}, o);
    const BSpline2& c = iters[k] == 0 ? f.initial : f.spline;
    const cv::Point2d off(20.0 - 20.0 * scale, 200.0 * k - 150.0 * scale + 110.0);
    for (const auto& p : pts)
      cv::circle(img,
                 cv::Point(static_cast<int>((off.x + scale * p.x()) * 16),
                           static_cast<int>((off.y + scale * p.y()) * 16)),
                 2 * 16, cv::Scalar(150, 150, 150), cv::FILLED, cv::LINE_AA, 4);
    polyline(img, c.control, cv::Scalar(230, 200, 160), scale, off, 1);
    polyline(img, sample_by_arc_length(c, 0.5), cv::Scalar(40, 60, 200), scale, off, 2);
    const CurveDistance d = curve_distance(c, pts);
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: %zu control points, mean distance %.2f px, max %.2f px",
                  iters[k] == 0 ? "plain B-spline on the points"
                                : ("SDM, " + std::to_string(iters[k]) + " iterations").c_str(),
                  c.control.size(), d.mean, d.hausdorff);
    text(img, buf, {20, 200 * k + 22});
  }
  write_png(dir / "fit_iterations.png", img);
}

void calibration_fit(const std::filesystem::path& dir) {
  const auto table = paper_descent_table();
  const DescentFit f = fit_descent(table);
  cv::Mat img(420, 560, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto X = [](double t) { return static_cast<int>(60 + t / 16.0 * 460); };
  const auto Y = [](double h) { return static_cast<int>(370 - h / 20.0 * 330); };
  cv::rectangle(img, {60, 40}, {520, 370}, cv::Scalar(0, 0, 0), 1);
  for (int t = 0; t <= 16; t += 4) text(img, std::to_string(t), {X(t) - 6, 390}, 0.4);
  for (int h = 0; h <= 20; h += 5) text(img, std::to_string(h), {30, Y(h) + 5}, 0.4);
  text(img, "stroke width t (mm)", {220, 412}, 0.45);
  text(img, "descent h - h_tip (mm)", {70, 30}, 0.45);
  cv::line(img, {X(0), Y(f.descent_for(0))}, {X(16), Y(f.descent_for(16))}, cv::Scalar(40, 60, 200),
           2, cv::LINE_AA);
  for (const auto& s : table)
    cv::circle(img, {X(s.width_mm), Y(s.descent_mm)}, 5, cv::Scalar(30, 30, 30), cv::FILLED,
               cv::LINE_AA);
  char buf[120];
  std::snprintf(buf, sizeof buf, "h - h_tip = %.3f t %+.3f,  R^2 = %.3f  (paper Table I)", f.w, f.b,
                f.r2);
  text(img, buf, {80, 60});
  write_png(dir / "calibration_fit.png", img);
}

void velocity_profile(const std::filesystem::path& dir) {
  // A stroke's moves at the default calibration: lower 25 mm, draw 120 mm, lift 25 mm, travel
  // 60 mm; a short 10 mm stroke after it (too short to reach cruise speed).
  struct Leg {
    const char* name;
    double d, v;
  };
  const Leg legs[] = {{"lower", 25, 150}, {"draw", 120, 80}, {"lift", 25, 150}, {"travel", 60, 150},
                      {"lower", 25, 150}, {"draw", 10, 80},  {"lift", 25, 150}};
  const double a = 400.0;
  double total = 0.0;
  for (const Leg& l : legs) total += trapezoid(l.d, l.v, a).duration();
  cv::Mat img(360, 900, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto X = [&](double t) { return static_cast<int>(60 + t / total * 800); };
  const auto Y = [](double v) { return static_cast<int>(310 - v / 160.0 * 260); };
  cv::rectangle(img, {60, 50}, {860, 310}, cv::Scalar(0, 0, 0), 1);
  double t0 = 0.0;
  std::vector<cv::Point> pts;
  for (const Leg& l : legs) {
    const TrapezoidProfile p = trapezoid(l.d, l.v, a);
    const double T = p.duration();
    for (int k = 0; k <= 100; ++k) {
      const double t = T * k / 100.0, h = T / 1000.0;
      const double v = (p.position(std::min(T, t + h)) - p.position(std::max(0.0, t - h))) /
                       (std::min(T, t + h) - std::max(0.0, t - h));
      pts.emplace_back(X(t0 + t), Y(v));
    }
    text(img, l.name, {X(t0 + 0.5 * T) - 18, 330}, 0.4);
    t0 += T;
  }
  cv::polylines(img, pts, false, cv::Scalar(40, 60, 200), 2, cv::LINE_AA);
  for (int v = 0; v <= 150; v += 50) text(img, std::to_string(v), {25, Y(v) + 5}, 0.4);
  char buf[160];
  std::snprintf(
      buf, sizeof buf,
      "speed (mm/s) against time, %.2f s in all; a = %.0f mm/s^2, drawing 80 mm/s, travel 150 mm/s",
      total, a);
  text(img, buf, {60, 35}, 0.45);
  write_png(dir / "velocity_profile.png", img);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: suiboku-figures DIR\n";
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    fit_iterations(dir);
    calibration_fit(dir);
    velocity_profile(dir);
    std::cout << "wrote fit_iterations.png, calibration_fit.png, velocity_profile.png to "
              << dir.string() << '\n';
  } catch (const Error& e) {
    std::cerr << "suiboku-figures: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
