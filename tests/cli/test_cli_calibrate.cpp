// Issue 14's round trip, headless, through the command line and dobot-sim: an arm whose brush,
// tip and paper differ from the default calibration is probed, paints the test sheet, is
// "photographed" by the simulator, and the photo is measured; then the bunny is painted on that
// arm with the new calibration and with the default one.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/robot/calibration.hpp"
#include "tests/support/sim_process.hpp"
#include "tests/support/temp_dir.hpp"

using suiboku::test::read_text;
using suiboku::test::TempDir;

namespace {

struct CliRun {
  int status;
  std::string output;
};

CliRun cli(const std::string& args) {
  const std::string cmd = std::string(SUIBOKU_CLI) + " " + args + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  CliRun r{-1, ""};
  if (!pipe) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int st = ::pclose(pipe);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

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

double ink_iou(const std::string& a_png, const std::string& b_png) {
  const cv::Mat a = cv::imread(a_png, cv::IMREAD_GRAYSCALE),
                b = cv::imread(b_png, cv::IMREAD_GRAYSCALE);
  if (a.empty() || a.size() != b.size()) return -1.0;
  std::vector<std::uint8_t> v(b.begin<std::uint8_t>(), b.end<std::uint8_t>());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  const double thr = 0.85 * v[v.size() / 2];
  const cv::Mat ia = a < thr, ib = b < thr;
  return cv::countNonZero(ia & ib) / std::max(1.0, double(cv::countNonZero(ia | ib)));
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
  double iou[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    std::string calibration;
    if (k == 0) calibration.append(" --calibration ").append(cal);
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
  }
  std::printf(
      "bunny on the hidden arm vs its preview: ink IoU %.3f with the measured calibration, "
      "%.3f with the default one\n",
      iou[0], iou[1]);
  EXPECT_GE(iou[0], 0.9);
  EXPECT_GT(iou[0], iou[1]);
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
