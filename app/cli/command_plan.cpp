// suiboku-cli plan PROJECT [--calibration FILE] [--order travel|artist] [--keep-direction]
//   -o PROGRAM.json [--preview OUT.png [--dpi D]]
// Plans the robot program for the project's picked strokes (core/planning/robot_program.hpp)
// against a calibration (default: resources/calibration.json) and prints its summary. An unsafe
// program is refused whole, nothing written. --preview renders the digital painting where the
// program puts it on the calibrated sheet (core/planning/robot_paper.hpp): the picture dobot-sim's
// --paper is compared with.
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command_outputs.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/plan_options.hpp"
#include "core/base/error.hpp"
#include "core/ink/brush_stroke.hpp"
#include "core/ink/ink_painting.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/image_io.hpp"
#include "core/pipeline/physical_painting.hpp"
#include "core/planning/robot_paper.hpp"

namespace suiboku::cli {
namespace {

// plan_program's errors name the stroke or motion; the user also needs the project's name.
RobotProgram plan_for_project(const std::string& project_file, const PlanInputs& in,
                              const ProgramOptions& options) {
  return naming_file(project_file, [&] {
    return plan_program(in.project.project.strokes, in.calibration, options);
  });
}

}  // namespace

int run_plan(const Arguments& args) {
  if (args.positional().size() != 1) throw UsageError("plan needs exactly one PROJECT file");
  const std::string out = args.required(kOutputOption);
  CommandOutputs outputs(args, {"-o", "--preview"}, {"--calibration"});
  const PlanInputs in = plan_inputs_from_arguments(args);
  const Calibration& calibration = in.calibration;
  const ProgramOptions& options = in.options;
  const LoadedProject& loaded = in.project;
  const RobotProgram program = plan_for_project(args.positional()[0], in, options);
  write_file_atomically(out, program_to_json(program));
  if (const auto preview = args.value(kPreviewOption)) {
    PaintingOptions po;
    po.paper = robot_paper_layout(calibration);
    po.dpi = static_cast<float>(args.number(kDpiOption).value_or(kDpiOption.range.default_value));
    po.seed = loaded.project.painting.seed;
    write_png(*preview,
              render_painting(digital_on_sheet(loaded.project, program, calibration), po));
    std::cout << "wrote " << *preview << ": the digital painting on the calibrated sheet\n";
  } else if (args.has(kDpiOption)) {
    throw UsageError("--dpi goes with --preview");
  }
  outputs.commit();
  // The naive plan for comparison: the artist's order, the brush loaded before every stroke.
  ProgramOptions naive_options = options;
  naive_options.artist_order = true;
  naive_options.dip_every_stroke = true;
  const ProgramSummary naive = plan_for_project(args.positional()[0], in, naive_options).summary;
  const WidthLaw law = width_law(calibration);
  // A few strokes named, then how many more: a painting's every taper may be narrower.
  constexpr std::size_t kNamed = 8;
  const auto& warnings = program.width_warnings;
  for (std::size_t i = 0; i < warnings.size() && i < kNamed; ++i)
    std::cerr << "warning: " << describe(warnings[i], law) << "\n";
  if (warnings.size() > kNamed)
    std::cerr << "warning: and " << warnings.size() - kNamed << " more strokes\n";
  const ProgramSummary& s = program.summary;
  std::cout << "wrote " << out << ": " << s.strokes << " strokes, " << s.dips << " dips, drawn "
            << s.drawn_mm << " mm, travel " << s.travel_mm << " mm (pen-up: artist order "
            << s.travel_artist_mm << " mm, travel order " << s.travel_ordered_mm
            << " mm), estimated " << s.time_s << " s, " << program.motions.size() << " motions\n"
            << "naive plan (artist order, a dip before every stroke): " << naive.dips << " dips, "
            << "estimated " << naive.time_s << " s; this plan takes " << s.time_s / naive.time_s
            << " of it\n";
  return 0;
}

}  // namespace suiboku::cli
