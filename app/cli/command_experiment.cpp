// suiboku-cli experiment turning-points --brush TRUTH.json [--calibration FILE] [-o TABLES.md]
//   [--paper OUT.png]
// suiboku-cli experiment deviation PROJECT --brush TRUTH.json [--calibration FILE]
//   [--paper OUT.png] [--physical OUT.png]
// On the simulated arm painting with the brush file's own truth (a bending, lagging
// brush: dobot/brush_truth.hpp) while the planner knows only the calibration
// (dobot/brush_experiments.hpp): `turning-points` is the paper's §VIII experiment, Tables II–IV's
// layout for the raw polyline, the plain B-spline, the SDM fit and the SDM fit led for the
// calibrated lag; `deviation` paints a project led and not led and prints how far the painted
// centre line strays from the planned curves, and the ink IoU of the arm's paper with the
// physical preview (core/pipeline/physical_painting.hpp).
#include <iomanip>
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command_outputs.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/plan_options.hpp"
#include "core/base/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/data_files.hpp"
#include "core/io/image_io.hpp"
#include "core/pipeline/physical_painting.hpp"
#include "core/planning/robot_paper.hpp"
#include "dobot/brush_experiments.hpp"

namespace suiboku::cli {
namespace {

Calibration planner_calibration(const Arguments& args) {
  return load_calibration(args.value(kCalibrationOption).value_or(default_calibration_path()));
}

// Every run on its own sheet, cropped to the curve and tiled: a column per curve (raw … led), a row
// per descent.
cv::Mat experiment_sheet(const std::vector<dobot::ExperimentRow>& rows, const Calibration& c) {
  PaintingOptions po;
  po.paper = robot_paper_layout(c);
  po.dpi = 100.0f;
  const InkRenderer renderer(po);
  const int columns = 4, descents = static_cast<int>(rows.size()) / columns;
  const cv::Size size = renderer.size();
  const cv::Rect crop(static_cast<int>(0.1 * size.width), static_cast<int>(0.2 * size.height),
                      static_cast<int>(0.8 * size.width), static_cast<int>(0.6 * size.height));
  cv::Mat sheet(crop.height * descents, crop.width * columns, CV_8UC3);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const int column = static_cast<int>(k) / descents, row = static_cast<int>(k) % descents;
    renderer.render(rows[k].painted)(crop).copyTo(
        sheet(cv::Rect(column * crop.width, row * crop.height, crop.width, crop.height)));
  }
  return sheet;
}

}  // namespace

int run_experiment_turning_points(const Arguments& args) {
  if (!args.positional().empty()) throw UsageError("experiment turning-points takes no file");
  CommandOutputs outputs(args, {"-o", "--paper"}, {"--brush", "--calibration"});
  const Calibration planner = planner_calibration(args);
  const BrushTruth truth = load_brush_truth(args.required(kBrushOption), planner);
  const auto experiment = dobot::turning_point_experiment(planner, truth);
  const std::string tables = dobot::experiment_tables(experiment);
  if (const auto out = args.value(kOutputOption)) write_file_atomically(*out, tables);
  if (const auto paper = args.value(kPaperOption))
    write_png(*paper, experiment_sheet(experiment.rows, planner));
  outputs.commit();
  std::cout << tables;
  return 0;
}

int run_experiment_deviation(const Arguments& args) {
  if (args.positional().size() != 1) throw UsageError("experiment deviation needs one PROJECT");
  CommandOutputs outputs(args, {"--paper", "--physical"}, {"--brush", "--calibration"});
  const PlanInputs in = plan_inputs_from_arguments(args);
  const BrushTruth truth = load_brush_truth(args.required(kBrushOption), in.calibration);
  PlanChoices choices = in.choices;
  choices.lead_for_lag = false;
  const PhysicalPainting plain = physical_painting(in.project.project, in.calibration, choices);
  choices.lead_for_lag = true;
  const PhysicalPainting led = physical_painting(in.project.project, in.calibration, choices);
  // The planned curves: each stroke's drawn points in the plan that is not led.
  std::map<std::uint64_t, std::vector<Eigen::Vector2d>> lines;
  for (const Motion& m : plain.program.motions)
    if (m.kind == MotionKind::Draw || m.kind == MotionKind::Lower)
      lines[m.stroke_id].push_back(m.target.head<2>());
  const std::vector<std::pair<std::uint64_t, std::vector<Eigen::Vector2d>>> planned(lines.begin(),
                                                                                    lines.end());
  const auto cut = dobot::painted_deviation(plain.program, in.calibration, truth, planned);
  const auto kept = dobot::painted_deviation(led.program, in.calibration, truth, planned);
  const InkRenderer renderer(led.options);
  const cv::Mat paper = renderer.render(kept.painted), physical = renderer.render(led.physical),
                digital = renderer.render(led.digital);
  if (const auto out = args.value(kPaperOption)) write_png(*out, paper);
  if (const auto out = args.value(kPhysicalPictureOption)) write_png(*out, physical);
  outputs.commit();
  std::cout << std::fixed << std::setprecision(3);
  for (const auto& [name, d] : {std::pair{"led", &kept}, {"not led", &cut}})
    std::cout << "painted centre line vs the planned curves, " << name << ": mean " << d->mean_mm
              << " mm (painted to planned " << d->painted_to_planned_mm << ", planned to painted "
              << d->planned_to_painted_mm << "), 95th percentile " << d->p95_mm << " mm\n";
  std::cout << "ink IoU of the arm's paper (led) with the physical preview "
            << dobot::ink_iou(paper, physical) << ", with the digital preview "
            << dobot::ink_iou(paper, digital) << "\n";
  return 0;
}

}  // namespace suiboku::cli
