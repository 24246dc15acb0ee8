// Inside / outside (paper §V.B, Fig. 8): a polyline is outside when it runs along the model's
// outer silhouette — the edge between the model and the paper in the silhouette mask of the same
// camera — and inside otherwise (suggestive contours, ridges, occluding contours in front of the
// model's own body).
//
//   silhouette_mask   CV_8UC1, 255 where the mesh covers the pixel centre (the depth buffer's
//                     coverage), 0 on the paper
//   silhouette_edges  CV_8UC1, 255 on the mask pixels that touch the paper (4-neighbours; the
//                     image border counts as paper)
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/base/option_spec.hpp"
#include "core/base/polyline2d.hpp"
#include "core/base/region.hpp"
#include "core/mesh/mesh.hpp"
#include "core/view/camera.hpp"

namespace suiboku {

inline constexpr OptionSpec kSilhouetteDistanceOption{
    .key = "max_distance_px",
    .unit = "px",
    .range = {0, 1000, 3, 10},
    .help = "how near the silhouette's edge a point of an outside line lies"};
inline constexpr OptionSpec kSilhouetteFractionOption{
    .key = "min_fraction",
    .range = {0, 1, 0.5, 100},
    .help = "the share of a line's points near the silhouette's edge for it to be outside"};

struct SilhouetteOptions {
  float max_distance_px = static_cast<float>(kSilhouetteDistanceOption.range.default_value);
  float min_fraction = static_cast<float>(kSilhouetteFractionOption.range.default_value);
};

cv::Mat silhouette_mask(const Mesh& mesh, const Camera& camera);
cv::Mat silhouette_edges(const cv::Mat& mask);

// One region per polyline.
std::vector<Region> classify_regions(const std::vector<Polyline2D>& polylines, const cv::Mat& mask,
                                     const SilhouetteOptions& options = {});

}  // namespace suiboku
