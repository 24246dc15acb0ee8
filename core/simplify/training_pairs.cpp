#include "core/simplify/training_pairs.hpp"

#include <opencv2/imgproc.hpp>

#include "core/lines/line_filters.hpp"
#include "core/lines/raster.hpp"
#include "core/lines/visibility.hpp"

namespace suiboku {
namespace {

// Every line type: boundaries and creases (a teapot's rim, a CAD part's edges) are strokes an
// ink painter keeps, so the network sees them in both images.
LineOptions all_lines() {
  return LineOptions{};
}

// Drops the polylines of `types` with fewer than `fraction` of their points within `max_px` of ink
// in `support` (white paper, dark lines).
void remove_unsupported_polylines(LineSet& lines, const cv::Mat& support, float max_px,
                                  float fraction, LineTypeSet types) {
  cv::Mat distance;
  cv::distanceTransform(support >= 128, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const auto supported = [&](const Polyline& line) {
    if (!types.has(line.type)) return true;
    std::size_t near = 0;
    for (const Eigen::Vector2f& p : line.image) {
      const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
      if (x >= 0 && y >= 0 && x < distance.cols && y < distance.rows &&
          distance.at<float>(y, x) <= max_px)
        ++near;
    }
    return static_cast<float>(near) >= fraction * static_cast<float>(line.image.size());
  };
  std::erase_if(lines.polylines, [&](const Polyline& l) { return !supported(l); });
}

}  // namespace

TrainingPairRenderer::TrainingPairRenderer(const Mesh& mesh, const TrainingTargetOptions& options)
    : mesh_(mesh),
      options_(options),
      curv_(compute_curvature(mesh)),
      smoothed_(smooth_mesh(mesh, options.smoothing)),
      smoothed_curv_(compute_curvature(smoothed_)) {
  // Thresholds of the target are in units of the ORIGINAL mesh's feature size, so that smoothing
  // (which flattens the curvature histogram) does not loosen them.
  smoothed_curv_.feature_size = curv_.feature_size;
}

TrainingPair TrainingPairRenderer::render(const Camera& camera) const {
  TrainingPair pair;
  const LineSet rough = extract_visible_lines(mesh_, curv_, camera, all_lines());
  pair.input = render_lines(rough, camera.width, camera.height);

  LineOptions strict = all_lines();
  strict.sc_threshold = options_.sc_threshold;
  strict.ar_threshold = options_.ar_threshold;
  strict.ar_min_ndotv = options_.ar_min_ndotv;
  strict.fade = false;
  const float scale = static_cast<float>(std::max(camera.width, camera.height)) / 1024.0f;
  const LineTypeSet smooth_types =
      LineTypeSet{}.add(LineType::Suggestive).add(LineType::ApparentRidge);
  LineSet coarse = extract_visible_lines(smoothed_, smoothed_curv_, camera, strict);
  remove_hidden_polylines(coarse);
  LineSet clean = extract_visible_lines(mesh_, curv_, camera, strict);
  remove_hidden_polylines(clean);
  remove_unsupported_polylines(clean, render_lines(coarse, camera.width, camera.height),
                               options_.support_px * scale, options_.support_fraction,
                               smooth_types);
  // Short SC and AR pieces are the clutter; contours, boundaries and creases stay whatever their
  // length (visibility and trimming cut a silhouette into short pieces that all belong to it).
  remove_short_polylines(clean, options_.min_length_px * scale, smooth_types);
  make_opaque(clean);
  RasterOptions uniform;
  uniform.width_px.fill(options_.width_px * scale);
  pair.target = render_lines(clean, camera.width, camera.height, uniform);
  return pair;
}

OrbitView random_training_view(std::mt19937& rng) {
  std::uniform_real_distribution<double> az(0.0, 360.0), el(-20.0, 50.0), dist(3.0, 6.0);
  OrbitView v;
  v.azimuth_deg = az(rng);
  v.elevation_deg = el(rng);
  v.distance_radii = dist(rng);
  return v;
}

}  // namespace suiboku
