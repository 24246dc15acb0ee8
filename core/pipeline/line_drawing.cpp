#include "core/pipeline/line_drawing.hpp"

#include "core/lines/visibility.hpp"

namespace suiboku {

LineDrawing line_drawing(const Mesh& mesh, const Camera& camera, const LineOptions& options) {
  LineDrawing drawing;
  drawing.curvature = compute_curvature(mesh);
  drawing.lines = extract_visible_lines(mesh, drawing.curvature, camera, options);
  return drawing;
}

}  // namespace suiboku
