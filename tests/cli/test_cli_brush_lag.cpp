// Issue 15 on the command line: `preview --physical` (the calibrated sheet as the lagging brush
// paints it, led or not) and its flags' errors.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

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
  EXPECT_LT(differing_pixels(a, c), differing_pixels(b, c));  // led is nearer the digital shape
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
