// The brush-lag experiments on the simulated arm, in-process: the programs' moves
// painted by dobot/sim_painter.hpp with the arm's own truth (dobot/brush_truth.hpp), the
// planner knowing only its calibration.
//
//   turning_point_experiment  the paper's §VIII experiment (Tables II–IV): the six-turning-point
//        curve (core/experiments/turning_points.hpp) drawn as a line image at the product's
//        painting scale (a default 1024² camera image planned onto the calibrated sheet), extracted
//        by the product's vectorizer (extract_drawn_curve) and painted at each descent as
//          raw     the extracted polyline itself (straight moves between its pixels: the paper's
//                  strokes "before B-spline fitting and optimization", §VI.A, VIII),
//          plain   the plain B-spline on its pixels (core/planning/stroke_fit.hpp
//          StrokeFit::initial), sdm     the SDM-optimized B-spline on them (StrokeFit::spline), led
//          the SDM spline with the handle led for the calibrated lag
//                  (core/robot/brush_lag.hpp compensate_path, pivots included);
//        the angles measured on the painted stroke's centre line (the brush's contact) with
//        5 mm chords at the ideal curve's turning points, and their mean error against the
//        curve's own angles
//   painted_deviation  a program painted on the arm: the distance between the painted centre line
//        and the curves the planner meant (each stroke's fitted B-spline on the sheet), in mm —
//        the mean of each painted point's distance to the nearest planned curve and of each
//        planned point's to the nearest painted line (a stroke that ends short counts), their
//        mean, and the 95th percentile of both together
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/experiments/turning_points.hpp"
#include "core/ink/brush_stroke.hpp"
#include "core/planning/robot_program.hpp"
#include "dobot/brush_truth.hpp"
#include "dobot/sim_engine.hpp"

namespace suiboku::dobot {

enum class ExperimentCurve : std::uint8_t { Raw, Plain, Sdm, Led };
std::string_view experiment_curve_name(ExperimentCurve c);

struct ExperimentRow {
  ExperimentCurve curve = ExperimentCurve::Raw;
  double descent_mm = 0.0;
  std::vector<double> angles_deg;  // at the six turning points
  double mean_error_deg = 0.0;
  std::vector<BrushStroke> painted;  // paper mm (core/planning/robot_paper.hpp)
};

struct TurningPointExperiment {
  DrawnCurve raw;  // the extracted polyline (sheet mm: the curve's own frame, centred)
  double raw_max_deviation_px = 0.0;  // its farthest pixel from the ideal curve
  std::vector<ExperimentRow> rows;
};

TurningPointExperiment turning_point_experiment(const Calibration& planner, const BrushTruth& truth,
                                                const std::vector<double>& descents_mm = {2, 3, 4,
                                                                                          5, 6});

// A line on the extracted raw polyline, Tables II–IV's layout (one table per curve) and a
// summary line of the four averages.
std::string experiment_tables(const TurningPointExperiment& experiment);

// The moves as the arm executes them (straight, each in its trapezoid's time), for the painter.
std::vector<ExecutedCommand> motions_trace(const std::vector<Motion>& motions);

struct PaintedDeviation {
  double mean_mm = 0.0, p95_mm = 0.0;  // over both ways
  double painted_to_planned_mm = 0.0, planned_to_painted_mm = 0.0;
  std::vector<BrushStroke> painted;
};
// `planned`: each stroke's intended centre line on the sheet in robot mm, by stroke id.
PaintedDeviation painted_deviation(
    const RobotProgram& program, const Calibration& planner, const BrushTruth& truth,
    const std::vector<std::pair<std::uint64_t, std::vector<Eigen::Vector2d>>>& planned);

// Ink IoU of two renderings of one sheet: ink where a pixel is darker than 0.85 × the second's
// median (its paper).
double ink_iou(const cv::Mat& a_bgr, const cv::Mat& b_bgr);

}  // namespace suiboku::dobot
