// A battery of hidden brushes, each calibrated as docs/calibration.md tells a user (probe, the
// default sheet, its photo, measure) on dobot-sim, then painting the bunny: on every brush the
// arm's paper agrees with the previews — `plan --preview` (the digital painting on the sheet) and
// `preview --physical` — stroke width by stroke width and in ink. The brushes differ in kind: a
// linear one, one that saturates, an S-shaped one, one with a dead zone at the tip, a convex one
// and one whose firm tip gives way to a belly that saturates; their tips sit 3 mm below to 3 mm
// above the tool point's nominal touch, their papers tilt about both axes by up to 1.5°.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/base/fixed_text.hpp"
#include "core/robot/calibration.hpp"
#include "tests/cli/cli_run.hpp"
#include "tests/cli/paper_compare.hpp"
#include "tests/support/sim_process.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku::test::paper_compare;
using suiboku::test::TempDir;

namespace {

struct HiddenBrush {
  const char* name;
  std::function<double(double)> width;  // mm at a descent (mm below the true touch)
  double tip_mm, tilt_x_deg, tilt_y_deg;
};

const HiddenBrush kBrushes[] = {
    {"linear", [](double d) { return 0.6 + d / 1.3; }, 0.0, 0.5, 0.0},
    {"saturating", [](double d) { return 0.56 + 9.5 * (1.0 - std::exp(-d / 4.0)); }, 2.2, 0.5,
     -0.45},
    {"s_shaped", [](double d) { return 0.5 + 11.0 / (1.0 + std::exp(-(d - 7.0) / 1.8)); }, -3.0,
     -1.0, 1.0},
    {"dead_zone", [](double d) { return d < 2.0 ? 0.8 : 0.8 + 0.9 * (d - 2.0); }, 3.0, 0.0, 1.5},
    {"convex", [](double d) { return 0.4 + 0.08 * std::pow(d, 1.5); }, -1.5, 1.5, 0.0},
    // A firm tip, then the belly opens, then it saturates.
    {"two_stage",
     [](double d) { return d < 3.0 ? 0.6 + 0.3 * d : std::min(1.5 + 0.9 * (d - 3.0), 10.5); }, 1.0,
     -0.7, -0.7},
};

void PrintTo(const HiddenBrush& b, std::ostream* os) {
  *os << b.name;
}

std::string brush_file(const HiddenBrush& b) {
  nlohmann::json table = nlohmann::json::array();
  for (double d = 0.0; d <= 24.0 + 1e-9; d += 0.25) table.push_back({d, b.width(d)});
  return nlohmann::json{
      {"suiboku_brush", 1},
      {"width_table", table},
      {"tip_mm", b.tip_mm},
      {"paper", {{"z_mm", -20.0}, {"tilt_x_deg", b.tilt_x_deg}, {"tilt_y_deg", b.tilt_y_deg}}}}
      .dump();
}

int run(const std::string& args, std::string* output = nullptr) {
  const suiboku::test::CliRun r = suiboku::test::cli(args);
  if (output) *output = r.output;
  return r.status;
}

class BrushBattery : public ::testing::TestWithParam<HiddenBrush> {
 protected:
  static void SetUpTestSuite() {
    bunny_dir_ = new TempDir;
    bunny_ = bunny_dir_->file("bunny.suiboku").string();
    ASSERT_EQ(run("paint " + std::string(SUIBOKU_MODELS_DIR) +
                  "/bunny.ply --size 512 --simplifier none -o " + bunny_),
              0);
  }
  static void TearDownTestSuite() { delete bunny_dir_; }
  static TempDir* bunny_dir_;
  static std::string bunny_;
};

TempDir* BrushBattery::bunny_dir_ = nullptr;
std::string BrushBattery::bunny_;

TEST_P(BrushBattery, CalibratedAsAUserWouldThePaperMatchesThePreviews) {
  const HiddenBrush& b = GetParam();
  TempDir dir;
  const std::string brush = dir.write("brush.json", brush_file(b)).string();
  const std::string script =
      dir.write("probe.txt", probe_script(b.tip_mm, b.tilt_x_deg, b.tilt_y_deg)).string();
  const std::string probed = dir.file("probed.json").string(),
                    sheet = dir.file("sheet.json").string(), photo = dir.file("photo.jpg").string(),
                    cal = dir.file("cal.json").string();
  std::string out;
  {
    suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                                  {"--brush", brush, "--time-scale", "20", "--photo", photo});
    ASSERT_FALSE(sim.port().empty());
    ASSERT_EQ(
        run("calibrate probe --port " + sim.port() + " --script " + script + " -o " + probed, &out),
        0)
        << out;
    ASSERT_EQ(
        run("calibrate sheet --port " + sim.port() + " --calibration " + probed + " -o " + sheet,
            &out),
        0)
        << out;
    ASSERT_EQ(sim.stop(), 0);
  }
  ASSERT_EQ(run("calibrate measure " + photo + " --sheet " + sheet + " -o " + cal, &out), 0) << out;
  const suiboku::Calibration c = suiboku::load_calibration(cal);
  const std::string preview = dir.file("preview.png").string(),
                    physical = dir.file("physical.png").string(),
                    paper = dir.file("paper.png").string(), program = dir.file("p.json").string();
  ASSERT_EQ(run("plan " + bunny_ + " --calibration " + cal + " -o " + program + " --preview " +
                    preview + " --dpi 150",
                &out),
            0)
      << out;
  ASSERT_EQ(run("preview " + bunny_ + " --calibration " + cal + " --physical -o " + physical +
                    " --dpi 150",
                &out),
            0)
      << out;
  {
    suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM, {"--brush", brush, "--time-scale", "20",
                                                      "--paper", paper, "--dpi", "150"});
    ASSERT_EQ(run("draw " + bunny_ + " --calibration " + cal + " --port " + sim.port() +
                      " --journal " + dir.file("journal").string(),
                  &out),
              0)
        << out;
    ASSERT_EQ(sim.stop(), 0);
  }
  const double iou_preview = ink_iou(paper, preview), iou_physical = ink_iou(paper, physical);
  const WidthFigures w = width_figures(stroke_width_errors(paper, preview, program, c, 150.0));
  const WidthFigures wp = width_figures(stroke_width_errors(paper, physical, program, c, 150.0));
  std::printf(
      "brush %-10s: table %zu rows from %.2f mm; ink IoU paper/plan-preview %.3f, "
      "paper/physical %.3f; strokes within 0.5 mm of the plan preview %zu of %zu (p90 %.2f mm), "
      "of the physical preview %zu of %zu\n",
      b.name, c.monotone_table.size(),
      c.monotone_table.empty() ? 0.0 : c.monotone_table.front().width_mm, iou_preview, iou_physical,
      w.within, w.strokes, w.p90, wp.within, wp.strokes);
  ASSERT_GE(w.strokes, 5u);
  EXPECT_GE(iou_physical, 0.9);
  EXPECT_GE(iou_preview, 0.9);
  EXPECT_GE(10 * w.within, 9 * w.strokes);
  EXPECT_GE(10 * wp.within, 9 * wp.strokes);
}

INSTANTIATE_TEST_SUITE_P(Hidden, BrushBattery, ::testing::ValuesIn(kBrushes),
                         [](const ::testing::TestParamInfo<HiddenBrush>& i) {
                           return std::string(i.param.name);
                         });

}  // namespace

namespace {

// A brush whose width does not grow with the descent is refused by dobot-sim naming its table,
// and a sheet painted by one that stops growing before the sheet's shallowest stroke is refused
// by `calibrate measure` naming the photo and what is wrong; neither writes its output.
TEST(BrushBatteryRefusals, WidthsThatDoNotGrowAreRefusedAndNothingIsWritten) {
  TempDir dir;
  const std::string flat = dir.write("flat.json", R"({"suiboku_brush": 1,
      "width_table": [[0, 3.0], [24, 3.0]]})")
                               .string();
  {
    const std::string cmd = std::string(SUIBOKU_DOBOT_SIM) + " --brush " + flat + " 2>&1";
    FILE* sim = popen(cmd.c_str(), "r");
    ASSERT_NE(sim, nullptr);
    std::string said;
    char buf[512];
    while (const std::size_t n = fread(buf, 1, sizeof buf, sim)) said.append(buf, n);
    const int status = pclose(sim);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 0) << said;
    EXPECT_NE(said.find(flat + ": width_table: the widths must not all be the same"),
              std::string::npos)
        << said;
  }
  // Saturated at 3 mm from a quarter of a millimetre on: every stroke of the sheet as wide.
  const std::string early = dir.write("early.json", R"({"suiboku_brush": 1,
      "width_table": [[0, 1.0], [0.25, 3.0], [24, 3.0]]})")
                                .string();
  const std::string sheet = dir.file("sheet.json").string(), photo = dir.file("photo.jpg").string(),
                    cal = dir.file("cal.json").string();
  {
    suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                                  {"--brush", early, "--time-scale", "20", "--photo", photo});
    ASSERT_FALSE(sim.port().empty());
    std::string out;
    ASSERT_EQ(run("calibrate sheet --port " + sim.port() + " -o " + sheet, &out), 0) << out;
    ASSERT_EQ(sim.stop(), 0);
  }
  std::string out;
  EXPECT_EQ(run("calibrate measure " + photo + " --sheet " + sheet + " -o " + cal, &out), 1);
  EXPECT_NE(out.find(photo + ": fewer than two strokes grow wider with the descent"),
            std::string::npos)
      << out;
  EXPECT_FALSE(std::filesystem::exists(cal));
}

}  // namespace

namespace {

// `plan` with the shipped calibration (the paper's line): the tapers narrower than the line's
// touch width are warned about by stroke, at most eight named, then how many more.
TEST(PlanWidthWarnings, TheNarrowTapersAreNamedAFewStrokesAtATime) {
  TempDir dir;
  const std::string project = dir.file("bunny.suiboku").string();
  ASSERT_EQ(run("paint " + std::string(SUIBOKU_MODELS_DIR) +
                "/bunny.ply --size 512 --simplifier none -o " + project),
            0);
  std::string out;
  ASSERT_EQ(run("plan " + project + " -o " + dir.file("p.json").string(), &out), 0) << out;
  std::size_t named = 0, at = 0;
  while ((at = out.find("warning: stroke ", at)) != std::string::npos) ++named, ++at;
  EXPECT_GE(named, 1u) << out;
  EXPECT_LE(named, 8u) << out;
  EXPECT_NE(out.find("narrower than the brush paints touching the paper by the calibration's line"),
            std::string::npos)
      << out;
  const suiboku::WidthLaw law = suiboku::width_law(suiboku::load_calibration(
      std::string(SUIBOKU_MODELS_DIR) + "/../resources/calibration.json"));
  const std::string touch_width =
      std::string("(").append(suiboku::fixed_text(law.narrowest_mm())).append(" mm)");
  EXPECT_NE(out.find(touch_width), std::string::npos) << out;
  if (named == 8) {
    EXPECT_NE(out.find(" more strokes"), std::string::npos) << out;
  }
}

}  // namespace
