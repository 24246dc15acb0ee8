// The map phase of planning, for a painting whose image is known: where its pixels go on the
// calibrated sheet. The frame is the preview's (core/strokes/stroke_bounds.hpp: centred on the
// image's centre, the image's half size or a picked curve's reach past it), so plan and preview
// place the painting alike and the scale never grows past the image's own fit: an 8 px line is
// drawn at the image's scale, not stretched across the sheet. With the paper's axis swap
// (x' = s(y − y_c) + x_o', y' = s(x − x_c) + y_o', ImageToRobot in robot_program.hpp).
#pragma once

#include <vector>

#include "core/planning/robot_program.hpp"
#include "core/robot/calibration.hpp"
#include "core/strokes/stroke_bounds.hpp"

namespace suiboku {

// The frame of a width × height image holding the fitted curves' samples (image pixels). The
// preview takes the strokes' points instead; the two differ only where a curve fitted to a stroke
// at the image's edge lies a fraction of a pixel farther out. Throws Error when there are no
// samples (nothing picked).
PaintingFrame program_frame(const std::vector<Eigen::Vector2d>& samples_px, int width_px,
                            int height_px);

// Throws Error when the calibration's margin leaves no room on the sheet.
ImageToRobot fit_frame_to_robot(const PaintingFrame& frame, const Calibration& calibration);

}  // namespace suiboku
