// The painting as SVG with real millimetre dimensions (width="…mm", viewBox in mm), so it opens
// in Inkscape at its size: one filled path per picked stroke — the variable-width outline of its
// brush sweep — grouped by style (one <g> per InkStyle), the Noutan gradient as a linear gradient
// along the stroke; and the centre lines as a separate, hidden Inkscape layer for pen-plotter
// toolchains. Kasure's bristle streaks are raster-only: its outline is filled at the mean
// coverage the bristles leave.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/ink/brush_stroke.hpp"
#include "core/ink/ink_painting.hpp"

namespace suiboku {

std::string painting_to_svg(const std::vector<BrushStroke>& strokes,
                            const PaintingOptions& options);
void save_painting_svg(const std::filesystem::path& path, const std::vector<BrushStroke>& strokes,
                       const PaintingOptions& options);

// The closed outline of a stroke's sweep (mm): left side forward, right side back, the droplet's
// tail point first.
std::vector<Eigen::Vector2f> stroke_outline(const BrushStroke& stroke, float droplet_tail);

}  // namespace suiboku
