#include "app/cli/command_specs.hpp"

#include <cctype>
#include <sstream>

#include "app/cli/cli_options.hpp"
#include "app/cli/commands.hpp"
#include "core/ink/ink_painting.hpp"
#include "core/lines/lines.hpp"
#include "core/pipeline/paint_pipeline.hpp"
#include "core/strokes/stroke_selection.hpp"
#include "core/vectorize/vectorize.hpp"

namespace suiboku::cli {
namespace {

const OptionGroup kCameraGroup{"camera",
                               {{&kAzimuthOption},
                                {&kElevationOption},
                                {&kDistanceOption},
                                {&kFovOption},
                                {&kMarginOption},
                                {&kOrthoOption},
                                {&kUpOption},
                                {&kCameraOption},
                                {&kSizeOption},
                                {&kSaveCameraOption}}};

const OptionGroup kPlanGroup{
    "plan", {{&kCalibrationOption}, {&kOrderOption}, {&kKeepDirectionOption}, {&kNoLeadOption}}};

constexpr bool kRequired = true;

// The commands, in the order the usage lists them.
const std::vector<CommandSpec> kCommands{
    {"lines",
     "MESH",
     "the mesh's visible lines for a view: occluding and suggestive contours, apparent ridges, "
     "boundaries, creases",
     {{&kOutputOption, kRequired, "OUT.png"},
      {&kSvgOption},
      {&kJsonOption},
      {&kLineTypesOption},
      {&kScThresholdOption},
      {&kArThresholdOption},
      {&kCreaseAngleOption},
      {&kNoFadeOption},
      {&kHiddenOption}},
     {&kCameraGroup},
     run_lines},
    {"render",
     "MESH",
     "the mesh shaded, for a view",
     {{&kOutputOption, kRequired, "OUT.png"}},
     {&kCameraGroup},
     run_render},
    {"simplify",
     "IN.png",
     "a line drawing cleaned by the CNN simplifier",
     {{&kOutputOption, kRequired, "OUT.png"},
      {&kModelOption},
      {&kSimplifierThresholdOption},
      {&kCompareOption}},
     {},
     run_simplify},
    {"training-pairs",
     "MESH",
     "rough and clean line drawings of random views, the simplifier's training data",
     {{&kOutputOption, kRequired, "DIR"},
      {&kViewsOption},
      {&kSeedOption},
      {&kSizeOption},
      {&kPrefixOption}},
     {},
     run_training_pairs},
    {"vectorize",
     "IN.png",
     "a clean drawing traced into polylines split at the He-Yung corners",
     {{&kOutputOption, kRequired, "POLYLINES.json"},
      {&kMuOption},
      {&kMinLengthOption},
      {&kPreviewOption}},
     {},
     run_vectorize},
    {"paint",
     "MESH",
     "the whole extraction, a mesh to brush strokes, saved as a project",
     {{&kOutputOption, kRequired, "PROJECT.suiboku"},
      {&kMuOption},
      {&kPickOption},
      {&kDetailOption},
      {&kSimplifierOption},
      {&kModelOption},
      {&kSimplifierThresholdOption},
      {&kRoughOption},
      {&kSimplifiedOption},
      {&kPreviewOption},
      {&kTimingsOption}},
     {&kCameraGroup},
     run_paint},
    {"info",
     "FILE",
     "checks a project or a mesh and summarises it, the painter's statistics",
     {},
     {},
     run_info},
    {"preview",
     "PROJECT",
     "the ink painting, as the digital preview or (--physical) as the calibrated brush paints it",
     {{&kOutputOption, kRequired, "PAINTING.png"},
      {&kDpiOption},
      {&kSvgOption},
      {&kPhysicalOption}},
     {&kPlanGroup},
     run_preview},
    {"style-sheet",
     "",
     "swatches of the ink styles and grids of the dipped ratio against the dip time",
     {{&kOutputOption, kRequired, "DIR"}, {&kDpiOption}},
     {},
     run_style_sheet},
    {"plan",
     "PROJECT",
     "the robot program; prints its time and the naive plan's",
     {{&kOutputOption, kRequired, "PROGRAM.json"}, {&kPreviewOption}, {&kDpiOption}},
     {&kPlanGroup},
     run_plan},
    {"draw",
     "PROJECT",
     "draws a project (or a PROGRAM.json) on a Dobot Magician or on dobot-sim",
     {{&kPortOption, kRequired},
      {&kInFlightOption},
      {&kResumeOption},
      {&kJournalOption},
      {&kHomeOption},
      {&kReplyTimeoutOption}},
     {&kPlanGroup},
     run_draw},
    {"ports", "", "the serial ports, likely Dobot Magicians flagged", {}, {}, run_ports},
    {"calibrate probe",
     "",
     "jog the arm to the paper's corners and the ink stones and probe their heights",
     {{&kPortOption, kRequired},
      {&kOutputOption, kRequired, "CALIBRATION.json"},
      {&kCalibrationOption},
      {&kScriptOption}},
     {},
     run_calibrate_probe},
    {"calibrate sheet",
     "",
     "paints the calibration test sheet: a stroke per descent (or, --lag, the lag strokes)",
     {{&kPortOption, kRequired},
      {&kOutputOption, kRequired, "SHEET.json"},
      {&kCalibrationOption},
      {&kDescentsOption},
      {&kSheetProgramOption},
      {&kLagOption},
      {&kHomeOption}},
     {},
     run_calibrate_sheet},
    {"calibrate measure",
     "PHOTO.jpg",
     "measures a photo of the sheet: the width-descent fit, or the brush's lag",
     {{&kSheetOption, kRequired},
      {&kOutputOption, kRequired, "CALIBRATION.json"},
      {&kPlotOption},
      {&kMarksOption},
      {&kMaxTiltOption}},
     {},
     run_calibrate_measure},
    {"experiment turning-points",
     "",
     "the paper's Tables II-IV on the simulated arm's hidden brush",
     {{&kBrushOption, kRequired},
      {&kCalibrationOption},
      {&kOutputOption, false, "TABLES.md"},
      {&kPaperOption}},
     {},
     run_experiment_turning_points},
    {"experiment deviation",
     "PROJECT",
     "the painted centre line against the plan on the hidden brush, led and not led",
     {{&kBrushOption, kRequired}, {&kPaperOption}, {&kPhysicalPictureOption}},
     {&kPlanGroup},
     run_experiment_deviation},
};

std::string option_synopsis(const CommandOption& o) {
  return suiboku::option_synopsis(*o.spec, o.value(), o.required);
}

// The command's synopsis line(s), after `lead` ("  " in the usage, "usage: suiboku-cli").
std::string synopsis(const CommandSpec& c, const std::string& lead) {
  std::vector<std::string> words{lead + std::string(c.name)};
  if (!c.operands.empty()) words.emplace_back(c.operands);
  for (const OptionGroup* g : c.groups)
    words.push_back(std::string("[").append(g->name).append("]"));
  for (const CommandOption& o : c.options)
    if (o.required) words.push_back(option_synopsis(o));
  for (const CommandOption& o : c.options)
    if (!o.required) words.push_back(option_synopsis(o));
  return wrap_words(words, 8);
}

std::string option_line(const CommandOption& o) {
  return option_help_line(*o.spec, o.value(), o.required);
}

constexpr const char* kExitStatus =
    "exit status: 0 done; 1 bad input or failed I/O (the message names the file and field);\n"
    "        2 a bad command line; 3 a drawing paused or stopped, to continue with --resume\n";

}  // namespace

int CommandSpec::first_argument() const {
  return name.find(' ') == std::string_view::npos ? 2 : 3;
}

std::vector<CommandOption> CommandSpec::all_options() const {
  std::vector<CommandOption> all = options;
  for (const OptionGroup* g : groups) all.insert(all.end(), g->options.begin(), g->options.end());
  return all;
}

const std::vector<CommandSpec>& command_specs() {
  return kCommands;
}

const CommandSpec* find_command(std::string_view first, std::string_view second) {
  for (const CommandSpec& c : command_specs()) {
    const auto space = c.name.find(' ');
    if (space == std::string_view::npos
            ? c.name == first
            : c.name.substr(0, space) == first && c.name.substr(space + 1) == second)
      return &c;
  }
  return nullptr;
}

std::string usage() {
  std::string out = "usage: suiboku-cli COMMAND ...\n";
  for (const CommandSpec& c : command_specs()) out += synopsis(c, "  ");
  for (const OptionGroup* g : {&kCameraGroup, &kPlanGroup}) {
    std::vector<std::string> words{std::string(g->name) + ":"};
    for (const CommandOption& o : g->options) words.push_back(option_synopsis(o));
    out += wrap_words(words, 8);
  }
  return out + "'suiboku-cli COMMAND --help' describes a command's options.\n" + kExitStatus;
}

std::string command_help(const CommandSpec& c) {
  std::ostringstream out;
  std::string summary(c.summary);
  summary[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(summary[0])));
  out << synopsis(c, "usage: suiboku-cli ") << '\n' << summary << ".\n";
  if (!c.options.empty()) out << "\noptions:\n";
  for (const CommandOption& o : c.options) out << option_line(o);
  for (const OptionGroup* g : c.groups) {
    out << '\n' << g->name << " options:\n";
    for (const CommandOption& o : g->options) out << option_line(o);
  }
  return out.str();
}

std::string group_help(std::string_view group) {
  std::string out;
  for (const CommandSpec& c : command_specs()) {
    const auto space = c.name.find(' ');
    if (space == std::string_view::npos || c.name.substr(0, space) != group) continue;
    out.append(synopsis(c, "  suiboku-cli ")).append("        ").append(c.summary).append("\n");
  }
  return out.empty() ? out
                     : "usage:\n" + out + "'suiboku-cli " + std::string(group) +
                           " STEP --help' describes a step's options.\n";
}

std::string help_all() {
  std::string out = usage();
  for (const CommandSpec& c : command_specs()) out.append("\n").append(command_help(c));
  return out;
}

}  // namespace suiboku::cli
