// A project's painting (core/pipeline/project.hpp → core/ink/ink_painting.hpp): its picked strokes
// as brush strokes on its paper (the camera image fitted inside the paper's margins), and the
// renderer's options for its paper and seed. What the preview, the exports and `suiboku-cli
// preview` all draw; and the painter's statistics of those strokes on that paper, which
// `suiboku-cli info` prints and the editor shows under the preview.
#pragma once

#include <vector>

#include "core/ink/brush_stroke.hpp"
#include "core/ink/ink_painting.hpp"
#include "core/pipeline/project.hpp"
#include "core/strokes/painter_statistics.hpp"

namespace suiboku {

std::vector<BrushStroke> painting_strokes(const Project& project);
PaintingOptions painting_options(const Project& project, float dpi = PaintingOptions{}.dpi);
// The image-to-paper map the painting uses (its frame fitted inside the paper's margins).
ImageToPaper painting_map(const Project& project);
// Lengths on the paper at painting_map's scale.
PainterStatistics painting_statistics(const Project& project,
                                      const PainterStatisticsOptions& options = {});

}  // namespace suiboku
