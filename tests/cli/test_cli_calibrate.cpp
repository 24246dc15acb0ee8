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
#include "tests/cli/paper_compare.hpp"
#include "tests/support/sim_process.hpp"
#include "tests/support/temp_dir.hpp"

using suiboku::test::read_text;
using namespace suiboku::test::paper_compare;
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

}  // namespace

TEST(CliCalibrate, ProbeSheetPhotoMeasureRecoversAHiddenBrush) {
  TempDir dir;
  const std::string brush = dir.write("brush.json", hidden_brush(kW, kB, kTip, kTiltDeg)).string();
  const std::string script = dir.write("probe.txt", probe_script(kTip, kTiltDeg, 0.0)).string();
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
  const double tip_error = plane.z({230.0, 0.0}) - touch_z(230.0, 0.0, kTip, kTiltDeg, 0.0);
  std::printf("b from the probed tip %.4f; referred to the true touch plane %.4f\n", fit.b,
              fit.b - tip_error);
  EXPECT_NEAR(fit.b - tip_error, kB, 0.05 * std::abs(kB));
  for (const double x : {180.0, 230.0, 280.0}) {
    std::printf("tip touch at x = %.0f: %.3f mm (hidden %.3f)\n", x, plane.z({x, 0.0}),
                touch_z(x, 0.0, kTip, kTiltDeg, 0.0));
    EXPECT_NEAR(plane.z({x, 0.0}), touch_z(x, 0.0, kTip, kTiltDeg, 0.0), 0.3);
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
    // The paper's own sheet: Table I's nine descents.
    const CliRun s = cli("calibrate sheet --port " + sim.port() + " -o " + sheet +
                         " --descents 2,4,6,8,10,12,14,16,18");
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
