// On the command line: `preview --physical` (the calibrated sheet as the lagging brush
// paints it, led or not) and its flags' errors.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/robot/calibration.hpp"
#include "tests/cli/cli_run.hpp"
#include "tests/support/temp_dir.hpp"

using suiboku::test::cli;
using suiboku::test::CliRun;
using suiboku::test::TempDir;

namespace {

const std::string kBunny = std::string(SUIBOKU_MODELS_DIR) + "/bunny.ply";

std::string lagging_calibration(const TempDir& dir) {
  suiboku::Calibration c;
  c.lag = {0.5, 0.3, 1.0};
  return dir.write("lag.json", suiboku::calibration_to_json(c)).string();
}

int differing_pixels(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::countNonZero(d.reshape(1) > 40);
}

// Where two renderings of one sheet have ink (darker than 0.85 × the paper's median), overlap
// over union: the shape, not how dark a double coat is.
double ink_iou(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat ga, gb;
  cv::cvtColor(a, ga, cv::COLOR_BGR2GRAY);
  cv::cvtColor(b, gb, cv::COLOR_BGR2GRAY);
  const double paper = cv::mean(gb)[0];  // nearly all paper
  const cv::Mat ia = ga < 0.85 * paper, ib = gb < 0.85 * paper;
  return cv::countNonZero(ia & ib) / std::max(1.0, double(cv::countNonZero(ia | ib)));
}

}  // namespace

TEST(CliBrushLag, PhysicalPreviewPaintsTheCalibratedSheetLedOrNot) {
  TempDir dir;
  const std::string project = dir.file("bunny.suiboku").string();
  ASSERT_EQ(cli("paint " + kBunny + " --size 512 -o " + project).status, 0);
  const std::string cal = lagging_calibration(dir);
  const auto led = dir.file("led.png"), cut = dir.file("cut.png"), plain = dir.file("plain.png");
  const CliRun r =
      cli("preview " + project + " --physical --calibration " + cal + " -o " + led.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("as the arm paints them (the calibrated lag, led)"), std::string::npos)
      << r.output;
  const CliRun n = cli("preview " + project + " --physical --no-lead --calibration " + cal +
                       " -o " + cut.string());
  ASSERT_EQ(n.status, 0) << n.output;
  EXPECT_NE(n.output.find("not led"), std::string::npos) << n.output;
  // The default calibration has no lag: its physical preview is the digital one on the sheet.
  ASSERT_EQ(cli("preview " + project + " --physical -o " + plain.string()).status, 0);
  const cv::Mat a = cv::imread(led.string()), b = cv::imread(cut.string()),
                c = cv::imread(plain.string());
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a.size(), cv::Size(709, 591));  // 120 × 100 mm at 150 dpi, not the project's paper
  EXPECT_GT(differing_pixels(a, b), 100);   // the lag shows when the handle is not led
  // Led, the ink keeps the digital shape; not led, the trailing brush moves it.
  const double led_iou = ink_iou(a, c), cut_iou = ink_iou(b, c);
  std::printf("ink IoU with the lagless sheet: led %.3f, not led %.3f\n", led_iou, cut_iou);
  EXPECT_GT(led_iou, cut_iou);
  EXPECT_GT(led_iou, 0.9);
}

TEST(CliBrushLag, PlanningFlagsGoWithPhysicalAndBadCalibrationsAreNamed) {
  TempDir dir;
  const std::string out = dir.file("p.png").string();
  const CliRun r = cli("preview nothing.suiboku --no-lead -o " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--no-lead goes with --physical"), std::string::npos) << r.output;
  const auto bad = dir.write("bad.json", R"({"suiboku_calibration": 1})");
  const auto project = dir.write("p.suiboku", "{}");
  const CliRun b = cli("preview " + project.string() + " --physical --calibration " + bad.string() +
                       " -o " + out);
  EXPECT_EQ(b.status, 1);
  EXPECT_NE(b.output.find("bad.json"), std::string::npos) << b.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

namespace {

// A brush that bends more than a line says: the trail 0.6 mm at the touch plane to 3.3 mm deep,
// swinging round over one lag; its widths are the default calibration's line.
constexpr const char* kBendingBrush = R"({"suiboku_brush": 1,
 "width_table": [[0, 0.68], [18, 15.96]],
 "lag": {"table": [[0, 0.6], [4, 1.4], [10, 2.4], [16, 3.0], [24, 3.3]],
         "relax_ratio": 1.0, "droplet_tail": 0.6}})";

// The line `calibrate measure` fits to that brush's lag sheet (CliCalibrate.LagSheet…).
std::string measured_calibration(const TempDir& dir) {
  suiboku::Calibration c;
  c.lag = {0.943, 0.133, 1.091};
  return dir.write("measured.json", suiboku::calibration_to_json(c)).string();
}

std::map<std::string, double> averages(const std::string& output) {
  std::map<std::string, double> out;
  const std::size_t at = output.find("average error:");
  std::istringstream in(output.substr(at + 14));
  std::string name, value;
  while (in >> name >> value) out[name] = std::stod(value);
  return out;
}

// Each row's average error (one per descent) in the table of `curve`.
std::vector<double> row_errors(const std::string& output, const std::string& curve) {
  std::istringstream rows(output.substr(output.find("\n" + curve + "\n") + curve.size() + 2));
  std::vector<double> out;
  std::string line;
  while (std::getline(rows, line) && line.rfind("average error:", 0) != 0) {
    if (line.empty() && !out.empty()) break;  // the next table
    if (line.rfind("| ", 0) == 0 && line.find(" mm |") != std::string::npos)
      out.push_back(std::stod(line.substr(line.find("**") + 2)));
  }
  return out;
}

}  // namespace

TEST(CliBrushLag, TheTurningPointExperimentOnAHiddenBendingBrush) {
  TempDir dir;
  const std::string brush = dir.write("brush.json", kBendingBrush).string();
  const auto tables = dir.file("tables.md"), paper = dir.file("tp.png");
  const CliRun r =
      cli("experiment turning-points --brush " + brush + " --calibration " +
          measured_calibration(dir) + " -o " + tables.string() + " --paper " + paper.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::cout << r.output.substr(r.output.find("average error:"));
  const auto a = averages(r.output);
  ASSERT_EQ(a.size(), 4u) << r.output;
  EXPECT_LE(a.at("led"), 3.0);  // the issue's bar (the paper: 8.8° with its optimization)
  EXPECT_LT(a.at("led"), a.at("sdm"));
  EXPECT_LT(a.at("led"), a.at("raw"));
  EXPECT_LT(a.at("sdm"), a.at("plain"));
  EXPECT_LT(a.at("raw"), a.at("plain"));
  // Raw is the polyline the vectorizer extracted from the curve's line drawing, one point per
  // skeleton pixel on the ink (tests/core/experiments/test_turning_points.cpp checks its geometry),
  // not the curve's 8 vertices.
  const std::string raw_key = "extracted by the vectorizer: ";
  const std::size_t raw_at = r.output.find(raw_key);
  ASSERT_NE(raw_at, std::string::npos) << r.output;
  EXPECT_GT(std::stoi(r.output.substr(raw_at + raw_key.size())), 500);
  const std::string far_key = "the farthest ";
  EXPECT_LE(std::stod(r.output.substr(r.output.find(far_key, raw_at) + far_key.size())), 1.5);
  // Row by row (one descent each): led the best, plain the worst, raw worse the deeper. Raw
  // against sdm is not the paper's order (docs/brush-lag.md) and is not asserted.
  const auto raw = row_errors(r.output, "raw"), plain_rows = row_errors(r.output, "plain"),
             sdm = row_errors(r.output, "sdm"), led = row_errors(r.output, "led");
  ASSERT_EQ(raw.size(), 5u);
  ASSERT_EQ(plain_rows.size(), 5u);
  ASSERT_EQ(sdm.size(), 5u);
  ASSERT_EQ(led.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_LT(led[k], std::min(raw[k], sdm[k])) << k;
    EXPECT_GT(plain_rows[k], std::max(raw[k], sdm[k])) << k;
    if (k) {
      EXPECT_GT(raw[k], raw[k - 1]) << k;
    }
  }
  EXPECT_EQ(suiboku::test::read_text(tables), r.output);
  EXPECT_FALSE(cv::imread(paper.string()).empty());
  // A calibration without a lag leads nothing: the led spline is the SDM spline.
  const CliRun plain = cli("experiment turning-points --brush " + brush);
  ASSERT_EQ(plain.status, 0) << plain.output;
  const auto b = averages(plain.output);
  EXPECT_DOUBLE_EQ(b.at("led"), b.at("sdm"));
  EXPECT_GT(b.at("led"), a.at("led") + 3.0);
}

TEST(CliBrushLag, TheBunnyPaintedOnTheBendingBrushKeepsItsPlannedCurves) {
  TempDir dir;
  const std::string project = dir.file("bunny.suiboku").string();
  ASSERT_EQ(cli("paint " + kBunny + " -o " + project).status, 0);
  const std::string brush = dir.write("brush.json", kBendingBrush).string();
  const CliRun r = cli("experiment deviation " + project + " --brush " + brush + " --calibration " +
                       measured_calibration(dir));
  ASSERT_EQ(r.status, 0) << r.output;
  std::cout << r.output;
  const auto number_after = [&](const std::string& text, const std::string& key) {
    const std::size_t at = text.find(key);
    EXPECT_NE(at, std::string::npos) << key;
    return std::stod(text.substr(at + key.size()));
  };
  const std::string led = r.output.substr(r.output.find(", led:")),
                    cut = r.output.substr(r.output.find(", not led:"));
  EXPECT_LE(number_after(led, "mean "), 0.5);
  // The ends: a trailing brush stops short of them unless the handle is led past.
  EXPECT_LT(number_after(led, "planned to painted "), number_after(cut, "planned to painted "));
  EXPECT_GE(number_after(r.output, "with the physical preview "), 0.9);
}

TEST(CliBrushLag, TheExperimentsRefuseBadInputByName) {
  TempDir dir;
  const auto tables = dir.file("t.md");
  EXPECT_EQ(cli("experiment").status, 2);
  EXPECT_EQ(cli("experiment turning-points -o " + tables.string()).status, 2);  // no --brush
  const auto bad = dir.write("bad.json", R"({"suiboku_brush": 1, "width_table": [[0, 1]]})");
  const CliRun r =
      cli("experiment turning-points --brush " + bad.string() + " -o " + tables.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("bad.json: width_table"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(tables));
  const CliRun d = cli("experiment deviation " + dir.write("p.suiboku", "{}").string() +
                       " --brush " + dir.write("b.json", kBendingBrush).string() + " --paper " +
                       dir.file("paper.png").string());
  EXPECT_EQ(d.status, 1);
  EXPECT_NE(d.output.find("p.suiboku"), std::string::npos) << d.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("paper.png")));
}
