#include "core/pipeline/paint_pipeline.hpp"

#include "core/base/error.hpp"
#include "core/lines/raster.hpp"
#include "core/lines/visibility.hpp"

namespace suiboku {

std::string_view simplifier_mode_name(SimplifierMode m) {
  return m == SimplifierMode::Neural ? "neural" : "none";
}

std::optional<SimplifierMode> parse_simplifier_mode(std::string_view name) {
  if (name == "neural") return SimplifierMode::Neural;
  if (name == "none") return SimplifierMode::None;
  return std::nullopt;
}

cv::Mat rough_drawing(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                      const LineOptions& options) {
  return render_lines(extract_visible_lines(mesh, curv, camera, options), camera.width,
                      camera.height);
}

cv::Mat simplified_drawing(const cv::Mat& rough, const PaintOptions& options,
                           const Simplifier* simplifier) {
  if (options.simplifier == SimplifierMode::None) {
    cv::Mat binary = rough >= 128;  // 255 paper, 0 ink
    return binary;
  }
  if (!simplifier) throw Error("the neural simplifier was asked for but no model is loaded");
  return options.simplifier_threshold ? simplifier->simplify(rough, *options.simplifier_threshold)
                                      : simplifier->simplify(rough);
}

PaintResult paint(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                  const PaintOptions& options, const Simplifier* simplifier) {
  PaintResult r;
  r.rough = rough_drawing(mesh, curv, camera, options.lines);
  r.simplified = simplified_drawing(r.rough, options, simplifier);
  r.mask = silhouette_mask(mesh, camera);
  r.polylines = vectorize(r.simplified, options.vectorize);
  r.regions = classify_regions(r.polylines, r.mask, options.silhouette);
  r.strokes = make_strokes(r.polylines, r.regions, options.pick, options.thickness, options.style);
  return r;
}

}  // namespace suiboku
