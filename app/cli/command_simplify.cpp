// suiboku-cli simplify IN.png -o OUT.png [--model PATH] [--threshold T] [--compare SIDE.png]
// Runs the contour simplifier (core/simplify/simplifier.hpp) on a line drawing and writes the
// binary result (black ink on white) for the vectorizer.
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command_outputs.hpp"
#include "app/cli/commands.hpp"
#include "core/io/data_files.hpp"
#include "core/io/image_io.hpp"
#include "core/simplify/simplifier.hpp"

namespace suiboku::cli {

int run_simplify(const Arguments& args) {
  if (args.positional().size() != 1) throw UsageError("simplify needs exactly one input image");
  const std::string out = args.required(kOutputOption);
  CommandOutputs outputs(args, {"-o", "--compare"}, {"--model"});
  const auto threshold = args.number(kSimplifierThresholdOption);
  const std::string model = args.value(kModelOption).value_or(default_model_path());
  const cv::Mat input = read_gray_image(args.positional()[0]);
  const Simplifier simplifier(model);
  const cv::Mat simplified = threshold ? simplifier.simplify(input, static_cast<float>(*threshold))
                                       : simplifier.simplify(input);
  write_png(out, simplified);
  if (const auto compare = args.value(kCompareOption)) {
    // Input and output side by side, with a grey rule between them.
    cv::Mat side(input.rows, 2 * input.cols + 4, CV_8UC1, cv::Scalar(160));
    input.copyTo(side(cv::Rect(0, 0, input.cols, input.rows)));
    simplified.copyTo(side(cv::Rect(input.cols + 4, 0, input.cols, input.rows)));
    write_png(*compare, side);
  }
  outputs.commit();
  std::cout << "wrote " << out << " (" << input.cols << "x" << input.rows << ", model " << model
            << ")\n";
  return 0;
}

}  // namespace suiboku::cli
