// suiboku-cli preview PROJECT -o painting.png [--dpi N] [--svg painting.svg]
// Renders the project's picked strokes as an ink painting on its paper (core/ink/ink_painting.hpp)
// and, optionally, as a millimetre-sized SVG (core/ink/painting_svg.hpp).
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/command_outputs.hpp"
#include "app/cli/commands.hpp"
#include "core/ink/ink_painting.hpp"
#include "core/ink/painting_svg.hpp"
#include "core/io/image_io.hpp"
#include "core/pipeline/project.hpp"
#include "core/pipeline/project_painting.hpp"

namespace suiboku::cli {

int run_preview(int argc, char** argv) {
  const Arguments args(argc, argv, 2, {{"-o", true}, {"--dpi", true}, {"--svg", true}});
  if (args.positional().size() != 1) throw UsageError("preview needs exactly one PROJECT file");
  const std::string out = args.required("-o");
  CommandOutputs outputs(args, {"-o", "--svg"});
  const double dpi = args.number("--dpi", 10.0, 1200.0).value_or(PaintingOptions{}.dpi);
  const LoadedProject loaded = load_project(args.positional()[0]);
  for (const std::string& w : loaded.warnings) std::cerr << "suiboku-cli: warning: " << w << '\n';
  const PaintingOptions options = painting_options(loaded.project, static_cast<float>(dpi));
  const std::vector<BrushStroke> strokes = painting_strokes(loaded.project);
  const cv::Mat painting = InkRenderer(options).render(strokes);
  write_png(out, painting);
  if (const auto svg = args.value("--svg")) save_painting_svg(*svg, strokes, options);
  outputs.commit();
  std::cout << "wrote " << out << ": " << strokes.size() << " strokes on " << options.paper.width_mm
            << " x " << options.paper.height_mm << " mm paper, " << painting.cols << "x"
            << painting.rows << " px at " << options.dpi << " dpi\n";
  return 0;
}

}  // namespace suiboku::cli
