// The map phase of planning: where a painting's image pixels go on the calibrated sheet. The
// frame (core/strokes/stroke_bounds.hpp) is the one the preview fits to its paper, so plan and
// preview agree; with the paper's axis swap (x' = s(y − y_c) + x_o', y' = s(x − x_c) + y_o',
// core/robot/robot_program.hpp's ImageToRobot) it is scaled to fill the sheet inside its margin.
#pragma once

#include "core/robot/calibration.hpp"
#include "core/robot/robot_program.hpp"
#include "core/strokes/stroke_bounds.hpp"

namespace suiboku {

// The frame of a plan: the image's (painting_frame) when options.image_width_px/height_px are
// set, as the CLI and the GUI set them from the project's camera; otherwise the picked strokes'
// own bounding box (a thin one widened to its longer side). Throws Error when no stroke is
// picked or the picked strokes are one point.
PaintingFrame program_frame(const StrokeSet& strokes, const ProgramOptions& options);

// Throws Error when the calibration's margin leaves no room on the sheet.
ImageToRobot fit_frame_to_robot(const PaintingFrame& frame, const Calibration& calibration);

}  // namespace suiboku
