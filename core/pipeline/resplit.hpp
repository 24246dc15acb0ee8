// Re-split at μ (paper §V.B, Split): the project's polylines split anew from its Vectorization at
// a new splitting ratio, as `paint` makes them (painter_polylines: classified inside / outside
// against the silhouette mask, joined, fragments dropped), and the
// vectorized strokes replaced as one StrokeEdit (core/strokes/stroke_edits.hpp) that keeps the
// picks, widths and styles of the strokes they overlap and the project's defaults elsewhere.
// The GUI's μ slider pushes the result as one undo step; nothing here changes the project.
#pragma once

#include <vector>

#include "core/pipeline/project.hpp"
#include "core/strokes/stroke_edits.hpp"
#include "core/vectorize/vectorize.hpp"

namespace suiboku {

struct Resplit {
  float mu = 0.0f;
  std::vector<Polyline2D> polylines;  // the project's polylines at `mu`
  StrokeEdit edit;                    // of project.strokes
};

// The defaults a split gives new strokes: the project's pick, thickness and style.
SplitDefaults split_defaults(const PaintOptions& options);

// `mask` is the extraction's silhouette (CV_8UC1, the camera's size). Throws Error when it is
// empty or of another size than the project's camera.
Resplit resplit(const Project& project, const Vectorization& vectorization, const cv::Mat& mask,
                float mu);

}  // namespace suiboku
