#include "core/pipeline/project_painting.hpp"

namespace suiboku {

std::vector<BrushStroke> painting_strokes(const Project& p) {
  return brush_strokes(
      p.strokes,
      fit_frame_to_paper(painting_frame(p.strokes, p.camera.width, p.camera.height),
                         p.painting.paper),
      {}, p.painting.ink);
}

PaintingOptions painting_options(const Project& p, float dpi) {
  PaintingOptions o;
  o.paper = p.painting.paper;
  o.seed = p.painting.seed;
  o.dpi = dpi;
  return o;
}

}  // namespace suiboku
