#include "core/pipeline/resplit.hpp"

#include "core/base/error.hpp"
#include "core/view/silhouette.hpp"

namespace suiboku {

SplitDefaults split_defaults(const PaintOptions& options) {
  SplitDefaults d;
  d.pick = options.pick;
  d.thickness = options.thickness;
  d.style = options.style;
  return d;
}

Resplit resplit(const Project& project, const Vectorization& vectorization, const cv::Mat& mask,
                float mu) {
  if (mask.empty() || mask.cols != project.camera.width || mask.rows != project.camera.height)
    throw Error("re-split: the silhouette mask is not of the project camera's size");
  Resplit r;
  r.mu = mu;
  // The painter's lines, as `paint` makes them (core/pipeline/paint_pipeline.hpp).
  RegionPolylines lines =
      painter_polylines(vectorization, mu, mask,
                        paper_mm_per_px(project.camera, project.painting.paper), project.options);
  r.polylines = std::move(lines.polylines);
  r.edit = edit_split(project.strokes, r.polylines, lines.regions, split_defaults(project.options));
  return r;
}

}  // namespace suiboku
