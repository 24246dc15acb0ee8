// suiboku-cli preview PROJECT -o painting.png [--dpi N] [--svg painting.svg]
//   [--physical [--calibration FILE] [--no-lead]]
// Renders the project's picked strokes as an ink painting on its paper (core/ink/ink_painting.hpp)
// and, optionally, as a millimetre-sized SVG (core/ink/painting_svg.hpp). --physical renders
// instead what the calibrated arm paints: the program's moves through the calibrated brush's lag
// on the calibrated sheet (core/pipeline/physical_painting.hpp).
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command_outputs.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/plan_options.hpp"
#include "core/base/error.hpp"
#include "core/ink/ink_painting.hpp"
#include "core/ink/painting_svg.hpp"
#include "core/io/image_io.hpp"
#include "core/pipeline/physical_painting.hpp"
#include "core/pipeline/project.hpp"
#include "core/pipeline/project_painting.hpp"

namespace suiboku::cli {
namespace {

struct Rendered {
  std::vector<BrushStroke> strokes;
  PaintingOptions options;
  std::string what;
};

Rendered physical(const Arguments& args, double dpi) {
  const PlanInputs in = plan_inputs_from_arguments(args);
  const PlanChoices& choices = in.choices;
  try {
    PhysicalPainting p =
        physical_painting(in.project.project, in.calibration, choices, static_cast<float>(dpi));
    const BrushLag& lag = in.calibration.lag;
    const std::string how = lag.none() ? "a brush without lag"
                                       : std::string("the calibrated lag, ") +
                                             (choices.lead_for_lag ? "led" : "not led");
    return {std::move(p.physical), p.options, " pieces as the arm paints them (" + how + ")"};
  } catch (const Error& e) {
    throw file_error(args.positional()[0], e.what());
  }
}

}  // namespace

int run_preview(const Arguments& args) {
  if (args.positional().size() != 1) throw UsageError("preview needs exactly one PROJECT file");
  const bool is_physical = args.has(kPhysicalOption);
  for (const char* f : {"--calibration", "--order", "--keep-direction", "--no-lead"})
    if (!is_physical && args.has(f)) throw UsageError(std::string(f) + " goes with --physical");
  const std::string out = args.required(kOutputOption);
  CommandOutputs outputs(args, {"-o", "--svg"}, {"--calibration"});
  const double dpi = args.number(kDpiOption).value_or(PaintingOptions{}.dpi);
  Rendered r;
  if (is_physical) {
    r = physical(args, dpi);
  } else {
    const LoadedProject loaded = load_project(args.positional()[0]);
    for (const std::string& w : loaded.warnings) std::cerr << "suiboku-cli: warning: " << w << '\n';
    r = {painting_strokes(loaded.project),
         painting_options(loaded.project, static_cast<float>(dpi)), " strokes"};
  }
  const cv::Mat painting = InkRenderer(r.options).render(r.strokes);
  write_png(out, painting);
  if (const auto svg = args.value(kSvgOption)) save_painting_svg(*svg, r.strokes, r.options);
  outputs.commit();
  std::cout << "wrote " << out << ": " << r.strokes.size() << r.what << " on "
            << r.options.paper.width_mm << " x " << r.options.paper.height_mm << " mm paper, "
            << painting.cols << "x" << painting.rows << " px at " << r.options.dpi << " dpi\n";
  return 0;
}

}  // namespace suiboku::cli
