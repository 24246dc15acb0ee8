// A stroke as the brush paints it, on paper: its centre line in millimetres (the edited
// polyline resampled evenly and lightly smoothed), the width t_i along it (Eq. 3 of the stroke's
// t_min, t_max, γ = 0.6, scaled to mm), the ink tone and, for Kasure, the running dryness
// D_kasure (core/ink/ink_model.hpp). The digital painting, its SVG and the simulated robot's paper
// all start from these.
//
//   centre_mm, width_mm, tone, dryness   n samples each (dryness empty unless Kasure)
//   tail_mm   empty (the digital strokes: the renderer's droplet cone before the first sample),
//             or n vectors: each sample's droplet tail, from its centre to the tail's tip, in mm
//             (the simulated arm's bending brush, dobot/sim_painter.hpp: the tail trails the
//             contact away from the handle and swings round at turns)
#pragma once

#include <vector>

#include "core/ink/ink_model.hpp"
#include "core/ink/paper.hpp"
#include "core/strokes/strokes.hpp"

namespace suiboku {

struct BrushStroke {
  std::uint64_t id = 0;
  StrokeStyle style;
  std::vector<Eigen::Vector2f> centre_mm;
  std::vector<float> width_mm;
  std::vector<float> tone;
  std::vector<float> dryness;
  std::vector<Eigen::Vector2f> tail_mm;
};

struct BrushOptions {
  float sample_step_px = 1.0f;  // resampling step along the stroke, simulation pixels
  float smoothing_px = 2.0f;    // Gaussian σ that takes the pixel staircase out of the polyline
  // Joints: where a stroke's end lies in the ink of an earlier picked stroke (two strokes meeting
  // end to end, or at a T), the later stroke stops at the edge of that ink instead of laying a
  // second coat on it — the dark blot of two overlapping tips. Its tip, and the droplet tail of
  // its first sample (this many first widths long, PaintingOptions::droplet_tail), stay clear.
  bool clear_joints = true;
  float droplet_tail = 0.8f;
};

// A polyline resampled every `step` along its length (the last point kept) and smoothed with a
// Gaussian of σ = `sigma` (end points stay; loops are smoothed round).
std::vector<Eigen::Vector2f> resample_and_smooth(const Polyline2D& line, float step, float sigma);

BrushStroke make_brush_stroke(const Stroke& stroke, const ImageToPaper& to_paper,
                              const BrushOptions& brush = {}, const InkOptions& ink = {});
// The picked strokes, in order, joints cleared (BrushOptions::clear_joints).
std::vector<BrushStroke> brush_strokes(const StrokeSet& strokes, const ImageToPaper& to_paper,
                                       const BrushOptions& brush = {}, const InkOptions& ink = {});

}  // namespace suiboku
