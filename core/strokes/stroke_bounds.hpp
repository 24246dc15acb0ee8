// Bounds on a painting's strokes, checked wherever strokes enter from outside (a project file,
// before planning or rendering): no stroke may send the planner or the renderer off the paper or
// make it allocate without bound.
//
//   every point within the image (width × height pixels) widened by kStrokeMarginFraction of its
//   larger side on each side; at least 2 points per stroke; at most kMaxStrokePoints per stroke,
//   kMaxStrokes strokes and kMaxPaintingPoints points in all.
//
// And the one frame that every image → paper mapping fits to the paper (the preview's digital
// paper, core/ink/paper.hpp; the robot's calibrated sheet, core/planning/robot_program.hpp; the
// GUI's arm marker): centred on the image's centre, half extents the image's own or, where a
// picked stroke reaches into the margin, that far. The scale therefore never grows past the
// image's own fit (an 8 px line is not blown up to fill the paper), a stroke in the margin
// shrinks preview and plan alike, and the two always agree.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/strokes/strokes.hpp"

namespace suiboku {

inline constexpr float kStrokeMarginFraction = 0.1f;
inline constexpr std::size_t kMaxStrokePoints = 100000;
inline constexpr std::size_t kMaxStrokes = 20000;
inline constexpr std::size_t kMaxPaintingPoints = 2000000;

// Throws Error "SOURCE: strokes.items[i] (stroke ID): WHAT" for the first stroke out of bounds.
void check_stroke_bounds(const StrokeSet& strokes, int width_px, int height_px,
                         const std::string& source);

struct PaintingFrame {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_extent_px = Eigen::Vector2d::Zero();  // > 0 on both axes
};

// The frame of the picked strokes in a width × height image. Throws Error when the image is
// empty.
PaintingFrame painting_frame(const StrokeSet& strokes, int width_px, int height_px);

}  // namespace suiboku
