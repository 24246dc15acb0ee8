// The line drawing of one view (paper §IV): curvature of the mesh (core/mesh/curvature.hpp), then
// occluding contours, suggestive contours, apparent ridges, boundaries and creases with hidden
// lines removed (core/lines/visibility.hpp). The CLI's `lines` draws it; `paint` and the editor's
// extraction (core/pipeline/extraction.hpp) compute the curvature once and reuse it across views.
//
//   mesh      a loaded Mesh (V: n × 3, F: m × 3)
//   camera    the view (its width × height is the image size)
//   result    the curvature (per vertex, with the feature size that scales the thresholds) and
//             the visible polylines, each with its image positions under `camera`
#pragma once

#include "core/lines/lines.hpp"
#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh.hpp"
#include "core/view/camera.hpp"

namespace suiboku {

struct LineDrawing {
  Curvature curvature;
  LineSet lines;
};

LineDrawing line_drawing(const Mesh& mesh, const Camera& camera, const LineOptions& options);

}  // namespace suiboku
