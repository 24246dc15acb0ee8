// The round trip, headless, through the command line and dobot-sim: an arm whose brush,
// tip and paper differ from the default calibration is probed, paints the test sheet, is
// "photographed" by the simulator, and the photo is measured; then the bunny is painted on that
// arm with the new calibration and with the default one: ink IoU with the preview, and each
// stroke's width on the simulated paper against the preview's along its centreline.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/planning/robot_paper.hpp"
#include "core/planning/robot_program.hpp"
#include "core/robot/calibration.hpp"
#include "tests/cli/cli_run.hpp"
#include "tests/support/sim_process.hpp"
#include "tests/support/temp_dir.hpp"

using suiboku::test::read_text;
using suiboku::test::TempDir;

namespace {

using suiboku::test::cli;
using suiboku::test::CliRun;

// The hidden arm: Table I's slope +30 % (w = 1.531 mm of descent per mm of width), the tip
// touching 3 mm higher than the default paper, the paper tilted 1° along x.
constexpr double kW = 1.178 * 1.3, kB = -0.801, kTip = 3.0, kTiltDeg = 1.0;

std::string hidden_brush(double w, double b, double tip, double tilt_deg) {
  nlohmann::json table = nlohmann::json::array();
  for (double d = 0.0; d <= 24.0; d += 2.0) table.push_back({d, std::max((d - b) / w, 0.0)});
  return nlohmann::json{{"suiboku_brush", 1},
                        {"width_table", table},
                        {"tip_mm", tip},
                        {"paper", {{"z_mm", -20.0}, {"tilt_x_deg", tilt_deg}}}}
      .dump();
}

// Where the hidden tip touches the paper (the sheet's centre is (230, 0)).
double touch_z(double x, double tip, double tilt_deg) {
  return -20.0 + tip + std::tan(tilt_deg * M_PI / 180.0) * (x - 230.0);
}

// The user's answers: jog onto each corner until the tip touches, step down 0.5 mm onto the
// centre until it touches, then onto each stone's ink.
std::string probe_script(double tip, double tilt_deg) {
  std::ostringstream s;
  for (const auto& [x, y] : {std::pair{180.0, -60.0}, {280.0, -60.0}, {280.0, 60.0}, {180.0, 60.0}})
    s << "goto " << x << ' ' << y << ' ' << touch_z(x, tip, tilt_deg) + 5.0 << "\ngoto " << x << ' '
      << y << ' ' << touch_z(x, tip, tilt_deg) << "\ncorner\njog z 5\n";
  // Down in 0.5 mm steps until it touches, back up one, then 0.1 mm steps until it touches.
  const double touch = touch_z(230.0, tip, tilt_deg), start = touch + 2.6;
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

// Ink: darker than 85 % of the preview's median (its bare paper).
double ink_threshold(const cv::Mat& preview) {
  std::vector<std::uint8_t> v(preview.begin<std::uint8_t>(), preview.end<std::uint8_t>());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return 0.85 * v[v.size() / 2];
}

double ink_iou(const std::string& a_png, const std::string& b_png) {
  const cv::Mat a = cv::imread(a_png, cv::IMREAD_GRAYSCALE),
                b = cv::imread(b_png, cv::IMREAD_GRAYSCALE);
  if (a.empty() || a.size() != b.size()) return -1.0;
  const double thr = ink_threshold(b);
  const cv::Mat ia = a < thr, ib = b < thr;
  return cv::countNonZero(ia & ib) / std::max(1.0, double(cv::countNonZero(ia | ib)));
}

// Each stroke's centreline on the sheet in pixels at `dpi`: the program's Lower and Draw targets
// of that stroke (what the arm was told to trace, not what either renderer drew), robot x, y
// mapped onto the paper the calibration describes (core/planning/robot_paper.hpp).
std::map<std::uint64_t, std::vector<cv::Point>> stroke_centrelines(const std::string& program_json,
                                                                   const suiboku::Calibration& c,
                                                                   double dpi) {
  const suiboku::RobotProgram program =
      suiboku::parse_program(read_text(program_json), program_json);
  std::map<std::uint64_t, std::vector<cv::Point>> lines;
  for (const suiboku::Motion& m : program.motions) {
    if (m.stroke_id == 0 ||
        (m.kind != suiboku::MotionKind::Lower && m.kind != suiboku::MotionKind::Draw))
      continue;
    const Eigen::Vector2f mm = suiboku::robot_to_paper_mm(m.target.head<2>(), c);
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

// Per stroke, the median along its centreline of (width on the simulated paper − width on the
// preview). The median and not the 90th percentile: where a stroke crosses or runs beside another
// the ink merges and the distance transform measures both (on both images, but not equally where
// one is wider), and its tapered ends are narrower than its body; those are a minority of a
// stroke's samples, which the median ignores and a 90th percentile would report. Strokes of
// fewer than 5 samples (5 mm) are all ends and are left out.
std::vector<double> stroke_width_errors(const std::string& paper_png,
                                        const std::string& preview_png,
                                        const std::string& program_json,
                                        const suiboku::Calibration& c, double dpi) {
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

struct WidthFigures {
  std::size_t strokes = 0, within = 0;
  double worst = 0.0, p90 = 0.0, mean = 0.0;
};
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

}  // namespace

TEST(CliCalibrate, ProbeSheetPhotoMeasureRecoversAHiddenBrush) {
  TempDir dir;
  const std::string brush = dir.write("brush.json", hidden_brush(kW, kB, kTip, kTiltDeg)).string();
  const std::string script = dir.write("probe.txt", probe_script(kTip, kTiltDeg)).string();
  const std::string probed = dir.file("probed.json").string(),
                    sheet = dir.file("sheet.json").string(), photo = dir.file("photo.jpg").string(),
                    cal = dir.file("cal.json").string();
  {
    suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                                  {"--brush", brush, "--time-scale", "20", "--photo", photo});
    ASSERT_FALSE(sim.port().empty());
    const CliRun p =
        cli("calibrate probe --port " + sim.port() + " --script " + script + " -o " + probed);
    ASSERT_EQ(p.status, 0) << p.output;
    EXPECT_NE(p.output.find("tilt 1.000 deg"), std::string::npos) << p.output;
    const CliRun s =
        cli("calibrate sheet --port " + sim.port() + " --calibration " + probed + " -o " + sheet);
    ASSERT_EQ(s.status, 0) << s.output;
    ASSERT_EQ(sim.stop(), 0);
  }
  const CliRun m =
      cli("calibrate measure " + photo + " --sheet " + sheet + " -o " + cal + " --plot " +
          dir.file("fit.png").string() + " --marks " + dir.file("marks.png").string());
  ASSERT_EQ(m.status, 0) << m.output;
  std::cout << m.output;
  const suiboku::Calibration c = suiboku::load_calibration(cal);
  const suiboku::DescentFit fit = suiboku::fit_descent(c.descent_table);
  std::printf("recovered w = %.4f (hidden %.4f), b = %.4f (hidden %.4f)\n", fit.w, kW, fit.b, kB);
  EXPECT_NEAR(fit.w, kW, 0.05 * kW);
  // b is measured from the probed tip, which the 0.5 mm steps leave up to 0.5 mm above the true
  // touch; referred to the true touch plane (what the painting depends on) it is the hidden b.
  const suiboku::PaperPlane plane = suiboku::fit_paper_plane(c.paper_probes);
  const double tip_error = plane.z({230.0, 0.0}) - touch_z(230.0, kTip, kTiltDeg);
  std::printf("b from the probed tip %.4f; referred to the true touch plane %.4f\n", fit.b,
              fit.b - tip_error);
  EXPECT_NEAR(fit.b - tip_error, kB, 0.05 * std::abs(kB));
  for (const double x : {180.0, 230.0, 280.0}) {
    std::printf("tip touch at x = %.0f: %.3f mm (hidden %.3f)\n", x, plane.z({x, 0.0}),
                touch_z(x, kTip, kTiltDeg));
    EXPECT_NEAR(plane.z({x, 0.0}), touch_z(x, kTip, kTiltDeg), 0.3);
  }
  EXPECT_FALSE(cv::imread(dir.file("fit.png").string()).empty());
  // The bunny on that arm, planned with the new calibration and with the default one: the
  // simulated paper against the digital preview on the same sheet.
  const std::string project = dir.file("bunny.suiboku").string();
  ASSERT_EQ(cli("paint " + std::string(SUIBOKU_MODELS_DIR) +
                "/bunny.ply --size 512 --simplifier "
                "none -o " +
                project)
                .status,
            0);
  // Third: the measured calibration without its monotone table (the fitted line only).
  suiboku::Calibration line_only = c;
  line_only.monotone_table.clear();
  const std::string cal_line =
      dir.write("cal_line.json", suiboku::calibration_to_json(line_only)).string();
  double iou[3] = {0.0, 0.0, 0.0};
  WidthFigures widths[3];
  const suiboku::Calibration calibrations[3] = {
      c,
      suiboku::load_calibration(std::string(SUIBOKU_MODELS_DIR) + "/../resources/calibration.json"),
      line_only};
  for (int k = 0; k < 3; ++k) {
    std::string calibration;
    if (k == 0) calibration.append(" --calibration ").append(cal);
    if (k == 2) calibration.append(" --calibration ").append(cal_line);
    const std::string n(1, static_cast<char>('0' + k));
    const std::string preview = dir.file("preview" + n + ".png").string(),
                      paper = dir.file("paper" + n + ".png").string();
    std::ostringstream plan, draw;
    plan << "plan " << project << calibration << " -o " << dir.file("p.json").string()
         << " --preview " << preview << " --dpi 150";
    ASSERT_EQ(cli(plan.str()).status, 0);
    suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM, {"--brush", brush, "--time-scale", "20",
                                                      "--paper", paper, "--dpi", "150"});
    draw << "draw " << project << calibration << " --port " << sim.port() << " --journal "
         << dir.file("j" + n).string();
    const CliRun d = cli(draw.str());
    ASSERT_EQ(d.status, 0) << d.output;
    ASSERT_EQ(sim.stop(), 0);
    iou[k] = ink_iou(paper, preview);
    widths[k] = width_figures(
        stroke_width_errors(paper, preview, dir.file("p.json").string(), calibrations[k], 150.0));
  }
  std::printf(
      "bunny on the hidden arm vs its preview: ink IoU %.3f with the measured calibration, "
      "%.3f with the default one, %.3f with the measured line alone (no monotone table)\n",
      iou[0], iou[1], iou[2]);
  EXPECT_GE(iou[0], 0.9);
  EXPECT_GT(iou[0], iou[1]);
  const char* names[3] = {"measured", "default", "measured line-only"};
  for (int k = 0; k < 3; ++k)
    std::printf(
        "stroke widths on the paper - preview (per-stroke median along the centreline), %s "
        "calibration: %zu strokes, %zu within 0.5 mm, |error| 90th percentile %.3f mm, worst "
        "%.3f mm, mean %+.3f mm\n",
        names[k], widths[k].strokes, widths[k].within, widths[k].p90, widths[k].worst,
        widths[k].mean);
  // The bunny's plan at --size 512 has 9 strokes (outline and inner lines), all long enough to
  // measure; fewer than 5 would mean the measurement lost its strokes.
  ASSERT_GE(widths[0].strokes, 5u);
  EXPECT_EQ(widths[0].within, widths[0].strokes) << "worst " << widths[0].worst << " mm";
  EXPECT_GT(widths[1].p90, widths[0].p90);
}

TEST(CliCalibrate, TableIPaintedByTheSimulatorMeasuresAsThePaper) {
  // A brush whose true widths are the paper's Table I, on the default paper and tip.
  TempDir dir;
  const double widths[9] = {3, 4, 5, 6.5, 10.5, 12, 13, 14, 14.5};
  nlohmann::json table = nlohmann::json::array({{0.0, 1.5}});
  for (int i = 0; i < 9; ++i) table.push_back({2.0 + 2.0 * i, widths[i]});
  table.push_back({24.0, 15.0});
  const std::string brush =
      dir.write("brush.json", nlohmann::json{{"suiboku_brush", 1}, {"width_table", table}}.dump())
          .string();
  const std::string sheet = dir.file("sheet.json").string(), photo = dir.file("photo.jpg").string();
  {
    suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                                  {"--brush", brush, "--time-scale", "20", "--photo", photo});
    ASSERT_FALSE(sim.port().empty());
    const CliRun s = cli("calibrate sheet --port " + sim.port() + " -o " + sheet);
    ASSERT_EQ(s.status, 0) << s.output;
    ASSERT_EQ(sim.stop(), 0);
  }
  const CliRun m = cli("calibrate measure " + photo + " --sheet " + sheet + " -o " +
                       dir.file("cal.json").string());
  ASSERT_EQ(m.status, 0) << m.output;
  std::cout << m.output;
  // The paper's w = 1.178, b = −0.801, R² = 0.957, to the last digit printed but for the
  // measuring's hundredths of a millimetre.
  const suiboku::DescentFit fit =
      suiboku::fit_descent(suiboku::load_calibration(dir.file("cal.json")).descent_table);
  EXPECT_NEAR(fit.w, 1.178, 0.005);
  EXPECT_NEAR(fit.b, -0.801, 0.01);
  EXPECT_NEAR(fit.r2, 0.957, 0.002);
  // Bad photos are clear errors naming the file.
  const CliRun blank = cli("calibrate measure " + sheet + " --sheet " + sheet + " -o " +
                           dir.file("x.json").string());
  EXPECT_EQ(blank.status, 1);
  EXPECT_NE(blank.output.find("not an image"), std::string::npos) << blank.output;
}

TEST(CliCalibrate, LagSheetRecoversAHiddenBrushsLag) {
  // A brush that bends: its contact trails the handle by a lag that is not a line in the descent
  // (the planner's model is), swings round over one lag (relax_ratio 1), a 0.6-width tail.
  TempDir dir;
  const std::vector<std::pair<double, double>> lag_table{
      {0.0, 0.6}, {4.0, 1.4}, {10.0, 2.4}, {16.0, 3.0}, {24.0, 3.3}};
  nlohmann::json brush_json = nlohmann::json::parse(hidden_brush(kW, kB, 0.0, 0.0));
  nlohmann::json table = nlohmann::json::array();
  for (const auto& [d, l] : lag_table) table.push_back({d, l});
  brush_json["lag"] = {{"table", table}, {"relax_ratio", 1.0}, {"droplet_tail", 0.6}};
  const std::string brush = dir.write("brush.json", brush_json.dump()).string();
  const std::string sheet = dir.file("lag_sheet.json").string(),
                    photo = dir.file("photo.jpg").string(), cal = dir.file("cal.json").string(),
                    plot = dir.file("lag.png").string();
  {
    suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                                  {"--brush", brush, "--time-scale", "20", "--photo", photo});
    ASSERT_FALSE(sim.port().empty());
    const CliRun s = cli("calibrate sheet --lag --port " + sim.port() + " -o " + sheet);
    ASSERT_EQ(s.status, 0) << s.output;
    EXPECT_NE(s.output.find("12 straight strokes (+u, -u, +v, -v) at descents 4 10 16 mm"),
              std::string::npos)
        << s.output;
    ASSERT_EQ(sim.stop(), 0);
  }
  const CliRun m =
      cli("calibrate measure " + photo + " --sheet " + sheet + " -o " + cal + " --plot " + plot);
  ASSERT_EQ(m.status, 0) << m.output;
  std::cout << m.output;
  EXPECT_NE(m.output.find("lag fit: lag = lag_mm + lag_per_mm * descent"), std::string::npos);
  // Per descent, each direction's lag from the printed table within 10 % of the hidden one.
  std::istringstream out(m.output);
  std::string line;
  std::map<double, std::vector<double>> by_descent;
  bool in_table = false;
  while (std::getline(out, line)) {
    if (line.find("lag strokes:") != std::string::npos) {
      in_table = true;
      continue;
    }
    std::istringstream row(line);
    double d = 0.0, w = 0.0, l = 0.0;
    std::string dir_name;
    if (in_table && row >> d >> dir_name >> w >> l)
      by_descent[d].push_back(l);
    else
      in_table = false;
  }
  const auto hidden = [&](double d) {
    for (std::size_t i = 1; i < lag_table.size(); ++i)
      if (d <= lag_table[i].first)
        return lag_table[i - 1].second + (d - lag_table[i - 1].first) /
                                             (lag_table[i].first - lag_table[i - 1].first) *
                                             (lag_table[i].second - lag_table[i - 1].second);
    return lag_table.back().second;
  };
  ASSERT_EQ(by_descent.size(), 3u) << m.output;
  for (const double d : {4.0, 10.0, 16.0}) {
    ASSERT_EQ(by_descent[d].size(), 4u) << d;
    double mean = 0.0;
    for (const double l : by_descent[d]) {
      EXPECT_NEAR(l, hidden(d), 0.1 * hidden(d)) << "descent " << d;
      mean += l / 4.0;
    }
    std::printf("descent %4.1f mm: hidden lag %.3f mm, recovered %.3f mm (mean of 4 directions)\n",
                d, hidden(d), mean);
  }
  // The calibration gains the fitted line (close to the points: the truth bends a little), the
  // widths it was painted with are kept.
  const suiboku::Calibration c = suiboku::load_calibration(cal);
  const suiboku::Calibration painted =
      suiboku::load_calibration(std::string(SUIBOKU_MODELS_DIR) + "/../resources/calibration.json");
  EXPECT_EQ(c.descent_table.size(), painted.descent_table.size());
  std::printf("calibrated lag line: %.3f + %.4f * descent mm, relax ratio %.3f (hidden 1)\n",
              c.lag.lag_mm, c.lag.lag_per_mm, c.lag.relax_ratio);
  // How fast the hairs swing round, from the turning-point curve: the hidden 1 within a grid step
  // or two (the grid's ratios are 2^(1/8) apart).
  EXPECT_NE(m.output.find("from the turning-point curve"), std::string::npos);
  EXPECT_NEAR(c.lag.relax_ratio, 1.0, 0.2);
  for (const double d : {4.0, 10.0, 16.0})
    EXPECT_NEAR(c.lag.lag_at(d), hidden(d), 0.15 * hidden(d)) << d;
  EXPECT_FALSE(cv::imread(plot).empty());
}
