// A project's painting (core/pipeline/project.hpp → core/ink/ink_painting.hpp): its picked strokes
// as brush strokes on its paper (the camera image fitted inside the paper's margins), and the
// renderer's options for its paper and seed. What the preview, the exports and `suiboku-cli
// preview` all draw.
#pragma once

#include <vector>

#include "core/ink/brush_stroke.hpp"
#include "core/ink/ink_painting.hpp"
#include "core/pipeline/project.hpp"

namespace suiboku {

std::vector<BrushStroke> painting_strokes(const Project& project);
PaintingOptions painting_options(const Project& project, float dpi = PaintingOptions{}.dpi);

}  // namespace suiboku
