#include "core/pipeline/project_painting.hpp"

namespace suiboku {

ImageToPaper painting_map(const Project& p) {
  return fit_frame_to_paper(painting_frame(p.strokes, p.camera.width, p.camera.height),
                            p.painting.paper);
}

std::vector<BrushStroke> painting_strokes(const Project& p) {
  return brush_strokes(p.strokes, painting_map(p), {}, p.painting.ink);
}

PainterStatistics painting_statistics(const Project& p, const PainterStatisticsOptions& options) {
  return painter_statistics(p.strokes, painting_map(p).scale_mm_per_px, options);
}

PaintingOptions painting_options(const Project& p, float dpi) {
  PaintingOptions o;
  o.paper = p.painting.paper;
  o.seed = p.painting.seed;
  o.dpi = dpi;
  return o;
}

}  // namespace suiboku
