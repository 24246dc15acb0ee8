// suiboku-cli vectorize IN.png [--mu 160] [--min-length PX] -o POLYLINES.json [--preview OUT.png]
// Vectorizes a binary contour drawing (the simplifier's output; ink below 128) into polylines
// split at He–Yung corners (core/vectorize/vectorize.hpp).
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command_outputs.hpp"
#include "app/cli/commands.hpp"
#include "core/io/image_io.hpp"
#include "core/vectorize/polylines_io.hpp"
#include "core/vectorize/vectorize.hpp"

namespace suiboku::cli {

int run_vectorize(const Arguments& args) {
  if (args.positional().size() != 1) throw UsageError("vectorize needs exactly one input image");
  const std::string out = args.required(kOutputOption);
  CommandOutputs outputs(args, {"-o", "--preview"});
  VectorizeOptions options;
  options.mu = static_cast<float>(args.number(kMuOption).value_or(options.mu));
  options.min_length_px =
      static_cast<float>(args.number(kMinLengthOption).value_or(options.min_length_px));
  const cv::Mat drawing = read_gray_image(args.positional()[0]);
  const std::vector<Polyline2D> polylines = vectorize(drawing, options);
  if (const auto preview = args.value(kPreviewOption))
    write_png(*preview, draw_polylines_coloured(polylines, drawing.cols, drawing.rows));
  save_polylines_json(out, polylines, drawing.cols, drawing.rows, options.mu);
  outputs.commit();
  std::size_t closed = 0;
  for (const auto& p : polylines) closed += p.closed;
  std::cout << "wrote " << out << ": " << polylines.size() << " polylines (" << closed
            << " closed) at mu " << options.mu << '\n';
  return 0;
}

}  // namespace suiboku::cli
