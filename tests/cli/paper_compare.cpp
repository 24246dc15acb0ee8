#include "tests/cli/paper_compare.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/planning/robot_paper.hpp"
#include "core/planning/robot_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace suiboku::test::paper_compare {
namespace {

// Ink: darker than 85 % of the preview's median (its bare paper).
double ink_threshold(const cv::Mat& preview) {
  std::vector<std::uint8_t> v(preview.begin<std::uint8_t>(), preview.end<std::uint8_t>());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return 0.85 * v[v.size() / 2];
}

// Each stroke's centreline on the sheet in pixels at `dpi`: the program's Lower and Draw targets
// of that stroke (what the arm was told to trace, not what either renderer drew), robot x, y
// mapped onto the paper the calibration describes (core/planning/robot_paper.hpp).
std::map<std::uint64_t, std::vector<cv::Point>> stroke_centrelines(const std::string& program_json,
                                                                   const Calibration& c,
                                                                   double dpi) {
  const RobotProgram program = parse_program(read_text(program_json), program_json);
  std::map<std::uint64_t, std::vector<cv::Point>> lines;
  for (const Motion& m : program.motions) {
    if (m.stroke_id == 0 || (m.kind != MotionKind::Lower && m.kind != MotionKind::Draw)) continue;
    const Eigen::Vector2f mm = robot_to_paper_mm(m.target.head<2>(), c);
    lines[m.stroke_id].emplace_back(static_cast<int>(std::lround(mm.x() * dpi / 25.4)),
                                    static_cast<int>(std::lround(mm.y() * dpi / 25.4)));
  }
  return lines;
}

// The ink's width in mm at every pixel: twice the distance to the nearest bare pixel, less the
// pixel the centre stands on (a line n pixels wide is n pixels from edge to edge, its centre
// (n + 1) / 2 from the first bare pixel).
cv::Mat ink_width_mm(const cv::Mat& gray, double threshold, double dpi) {
  const cv::Mat ink = gray < threshold;
  cv::Mat d;
  cv::distanceTransform(ink, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat w = cv::max(2.0 * d - 1.0, 0.0);
  return w * (25.4 / dpi);
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

double touch_z(double x, double y, double tip, double tilt_x_deg, double tilt_y_deg) {
  return -20.0 + tip + std::tan(tilt_x_deg * M_PI / 180.0) * (x - 230.0) +
         std::tan(tilt_y_deg * M_PI / 180.0) * y;
}

// The user's answers: jog onto each corner until the tip touches, step down 0.5 mm onto the
// centre until it touches, then onto each stone's ink.
std::string probe_script(double tip, double tilt_x_deg, double tilt_y_deg) {
  std::ostringstream s;
  for (const auto& [x, y] : {std::pair{180.0, -60.0}, {280.0, -60.0}, {280.0, 60.0}, {180.0, 60.0}})
    s << "goto " << x << ' ' << y << ' ' << touch_z(x, y, tip, tilt_x_deg, tilt_y_deg) + 5.0
      << "\ngoto " << x << ' ' << y << ' ' << touch_z(x, y, tip, tilt_x_deg, tilt_y_deg)
      << "\ncorner\njog z 5\n";
  // Down in 0.5 mm steps until it touches, back up one, then 0.1 mm steps until it touches.
  const double touch = touch_z(230.0, 0.0, tip, tilt_x_deg, tilt_y_deg), start = touch + 2.6;
  s << "goto 230 0 " << start << '\n';
  double z = start;
  for (; z > touch; z -= 0.5) s << "down\n";
  s << "up\n";
  for (z += 0.5; z > touch + 1e-9; z -= 0.1) s << "down 0.1\n";
  s << "tip\njog z 10\n"
    << "goto 205 110 -5\ngoto 205 110 -15\nlight\njog z 10\n"
    << "goto 255 110 -5\ngoto 255 110 -15\nthick\njog z 10\ndone\n";
  return s.str();
}

double ink_iou(const std::string& a_png, const std::string& b_png) {
  const cv::Mat a = cv::imread(a_png, cv::IMREAD_GRAYSCALE),
                b = cv::imread(b_png, cv::IMREAD_GRAYSCALE);
  if (a.empty() || a.size() != b.size()) return -1.0;
  const double thr = ink_threshold(b);
  const cv::Mat ia = a < thr, ib = b < thr;
  return cv::countNonZero(ia & ib) / std::max(1.0, double(cv::countNonZero(ia | ib)));
}

// Per stroke, the median along its centreline of (width on the simulated paper − width on the
// preview). The median and not the 90th percentile: where a stroke crosses or runs beside another
// the ink merges and the distance transform measures both (on both images, but not equally where
// one is wider), and its tapered ends are narrower than its body; those are a minority of a
// stroke's samples, which the median ignores and a 90th percentile would report. Strokes of
// fewer than 5 samples (5 mm) are all ends and are left out.
std::vector<double> stroke_width_errors(const std::string& paper_png,
                                        const std::string& preview_png,
                                        const std::string& program_json, const Calibration& c,
                                        double dpi) {
  const cv::Mat paper = cv::imread(paper_png, cv::IMREAD_GRAYSCALE),
                preview = cv::imread(preview_png, cv::IMREAD_GRAYSCALE);
  if (paper.empty() || paper.size() != preview.size()) return {};
  const double thr = ink_threshold(preview);
  const cv::Mat wp = ink_width_mm(paper, thr, dpi), wv = ink_width_mm(preview, thr, dpi);
  const cv::Rect inside({0, 0}, paper.size());
  std::vector<double> errors;
  for (const auto& [id, line] : stroke_centrelines(program_json, c, dpi)) {
    std::vector<double> diff;
    for (const cv::Point& p : line)
      if (inside.contains(p)) diff.push_back(wp.at<float>(p) - wv.at<float>(p));
    if (diff.size() >= 5) errors.push_back(median(diff));
  }
  return errors;
}

WidthFigures width_figures(const std::vector<double>& errors) {
  WidthFigures f;
  f.strokes = errors.size();
  std::vector<double> a;
  for (const double e : errors) {
    a.push_back(std::abs(e));
    f.mean += e / std::max<std::size_t>(1, errors.size());
    if (std::abs(e) <= 0.5) ++f.within;
  }
  if (a.empty()) return f;
  std::sort(a.begin(), a.end());
  f.worst = a.back();
  f.p90 = a[std::min(a.size() - 1, a.size() * 9 / 10)];
  return f;
}

}  // namespace suiboku::test::paper_compare
