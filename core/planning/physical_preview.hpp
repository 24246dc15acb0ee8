// What the arm will paint ("what you see is what the arm paints"): a program's strokes as
// the pressed brush's contact draws them under the calibration's lag model
// (core/robot/brush_lag.hpp), on the calibrated sheet (core/planning/robot_paper.hpp), so the
// artist sees the corners the arm will produce — cut when the plan is not led
// (ProgramOptions::compensate_lag off), kept when it is.
//
//   contact_runs      the program's moves below the touch plane (the probed paper plane), walked
//                     every step_mm: the handle, its descent and the contact, one run for each
//                     time the brush touches the paper
//   physical_strokes  those runs as brush strokes on the robot paper (robot_paper_layout): the
//                     contact as centre line, the width the calibration's width ↔ descent curve
//                     gives the descent, the style, tone and dryness of the digital stroke of the
//                     same id at the same share of its painted length
#pragma once

#include <vector>

#include "core/ink/brush_stroke.hpp"
#include "core/planning/robot_program.hpp"

namespace suiboku {

struct ContactRun {
  std::uint64_t stroke_id = 0;
  std::vector<Eigen::Vector2d> handle, contact;  // robot mm
  std::vector<double> descent_mm;
};

std::vector<ContactRun> contact_runs(const std::vector<Motion>& motions, const Calibration& c,
                                     double step_mm = 0.25);

// `digital`: the painting's brush strokes on the robot paper (brush_strokes with
// image_to_robot_paper), for the look of each stroke; a run whose stroke is not among them takes
// the first one's look.
std::vector<BrushStroke> physical_strokes(const std::vector<ContactRun>& runs, const Calibration& c,
                                          const std::vector<BrushStroke>& digital);

}  // namespace suiboku
