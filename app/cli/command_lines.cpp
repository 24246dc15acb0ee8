// suiboku-cli lines MESH [camera options] [--types oc,sc,ar,boundary,crease] [--sc-threshold X]
//   [--ar-threshold X] [--crease-angle DEG] [--no-fade] [--hidden] -o OUT.png [--svg OUT.svg]
//   [--json OUT.json]
#include <array>
#include <iostream>
#include <sstream>

#include "app/cli/camera_options.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command_outputs.hpp"
#include "app/cli/commands.hpp"
#include "core/io/image_io.hpp"
#include "core/lines/lines_io.hpp"
#include "core/lines/raster.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/pipeline/line_drawing.hpp"

namespace suiboku::cli {
namespace {

LineTypeSet parse_types(const std::string& text) {
  LineTypeSet set;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto type = parse_line_type(item);
    if (!type)
      throw UsageError("--types: unknown line type '" + item +
                       "' (use oc, sc, ar, boundary, crease)");
    set.add(*type);
  }
  if (set.bits == 0) throw UsageError("--types: no line type given");
  return set;
}

}  // namespace

int run_lines(const Arguments& args) {
  if (args.positional().size() != 1) throw UsageError("lines needs exactly one MESH file");
  const std::string out_png = args.required(kOutputOption);
  CommandOutputs outputs(args, {"-o", "--svg", "--json", "--save-camera"}, {"--camera"});

  LineOptions options;
  if (const auto t = args.value(kLineTypesOption)) options.types = parse_types(*t);
  options.sc_threshold =
      static_cast<float>(args.number(kScThresholdOption).value_or(options.sc_threshold));
  options.ar_threshold =
      static_cast<float>(args.number(kArThresholdOption).value_or(options.ar_threshold));
  options.crease_angle_deg =
      static_cast<float>(args.number(kCreaseAngleOption).value_or(options.crease_angle_deg));
  options.fade = !args.has(kNoFadeOption);

  const std::string mesh_path = args.positional()[0];
  const Mesh mesh = load_mesh(mesh_path);
  const Camera camera = camera_from_arguments(args, mesh);
  const LineDrawing drawing = line_drawing(mesh, camera, options);
  const LineSet& lines = drawing.lines;

  RasterOptions raster;
  raster.draw_hidden = args.has(kHiddenOption);
  write_png(out_png, render_lines(lines, camera.width, camera.height, raster));
  if (const auto svg = args.value(kSvgOption))
    save_lines_svg(*svg, lines, camera.width, camera.height, raster);
  if (const auto json = args.value(kJsonOption))
    save_lines_json(*json, lines, camera, {mesh_path, drawing.curvature.feature_size});

  outputs.commit();
  std::array<int, kLineTypeCount> count{};
  for (const Polyline& p : lines.polylines)
    if (p.visible) ++count[static_cast<std::size_t>(p.type)];
  std::cout << "wrote " << out_png << " (" << camera.width << "x" << camera.height
            << "); visible polylines:";
  for (int t = 0; t < kLineTypeCount; ++t)
    if (options.types.has(static_cast<LineType>(t)))
      std::cout << ' ' << line_type_name(static_cast<LineType>(t)) << ' '
                << count[static_cast<std::size_t>(t)];
  std::cout << '\n';
  return 0;
}

}  // namespace suiboku::cli
