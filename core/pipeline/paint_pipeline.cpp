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

bool StageHooks::next(int percent, const char* stage) const {
  if (progress) progress(percent, stage);
  return !(cancelled && cancelled());
}

std::optional<PaintResult> paint(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                                 const PaintOptions& options, const Simplifier* simplifier,
                                 const StageHooks& hooks) {
  PaintResult r;
  if (!hooks.next(40, "lines")) return std::nullopt;
  r.rough = rough_drawing(mesh, curv, camera, options.lines);
  if (!hooks.next(60, "simplifier")) return std::nullopt;
  r.simplified = simplified_drawing(r.rough, options, simplifier);
  if (!hooks.next(80, "silhouette")) return std::nullopt;
  r.mask = silhouette_mask(mesh, camera);
  if (!hooks.next(85, "vectorization")) return std::nullopt;
  r.vectorization = std::make_shared<const Vectorization>(r.simplified, options.vectorize);
  r.polylines = r.vectorization->split(options.vectorize.mu);
  r.regions = classify_regions(r.polylines, r.mask, options.silhouette);
  r.strokes = make_strokes(r.polylines, r.regions, options.pick, options.thickness, options.style);
  return r;
}

PaintResult paint(const Mesh& mesh, const Curvature& curv, const Camera& camera,
                  const PaintOptions& options, const Simplifier* simplifier) {
  return *paint(mesh, curv, camera, options, simplifier, StageHooks{});
}

}  // namespace suiboku
