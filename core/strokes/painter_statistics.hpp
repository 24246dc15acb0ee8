// Painter's statistics of a stroke set: what an ink painter sees at a glance in a painting — how
// many strokes are drawn (outside on the silhouette / inside), how long they are on the paper,
// how many are mere dots, and whether any two double each other (core/strokes/side_by_side.hpp).
// `suiboku-cli info` prints them and the editor shows them under the preview.
//
//   mm_per_px  the image-to-paper scale of the painting (core/ink/paper.hpp)
//   lengths are of the picked strokes' polylines on the paper, in mm
#pragma once

#include <cstddef>

#include "core/strokes/side_by_side.hpp"
#include "core/strokes/strokes.hpp"

namespace suiboku {

struct PainterStatisticsOptions {
  float short_mm = 10.0f;  // a picked stroke shorter than this reads as a dot or a dash
  SideBySideOptions side_by_side;
};

struct PainterStatistics {
  std::size_t picked = 0, outside = 0, inside = 0;
  float median_mm = 0.0f, total_mm = 0.0f;
  float short_share = 0.0f;  // of the picked strokes, shorter than short_mm (0 … 1)
  std::size_t side_by_side_pairs = 0;
};

PainterStatistics painter_statistics(const StrokeSet& strokes, float mm_per_px,
                                     const PainterStatisticsOptions& options = {});

}  // namespace suiboku
