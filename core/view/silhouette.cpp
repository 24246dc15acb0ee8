#include "core/view/silhouette.hpp"

#include <opencv2/imgproc.hpp>

#include "core/base/error.hpp"
#include "core/view/depth_buffer.hpp"

namespace suiboku {

cv::Mat silhouette_mask(const Mesh& mesh, const Camera& camera) {
  const DepthBuffer depth = rasterize_depth(mesh, camera);
  cv::Mat mask(depth.height, depth.width, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < depth.height; ++y) {
    uchar* row = mask.ptr<uchar>(y);
    for (int x = 0; x < depth.width; ++x)
      if (depth.face[static_cast<std::size_t>(depth.index(x, y))] >= 0) row[x] = 255;
  }
  return mask;
}

cv::Mat silhouette_edges(const cv::Mat& mask) {
  if (mask.type() != CV_8UC1) throw Error("silhouette_edges needs a CV_8UC1 mask");
  cv::Mat eroded;
  // The image border is paper: erode with a zero border.
  cv::erode(mask, eroded, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}), {-1, -1}, 1,
            cv::BORDER_CONSTANT, cv::Scalar(0));
  return mask & ~eroded;
}

std::vector<Region> classify_regions(const std::vector<Polyline2D>& polylines, const cv::Mat& mask,
                                     const SilhouetteOptions& options) {
  cv::Mat distance;
  cv::distanceTransform(~silhouette_edges(mask), distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<Region> regions;
  regions.reserve(polylines.size());
  for (const Polyline2D& line : polylines) {
    std::size_t near = 0;
    for (const Eigen::Vector2f& p : line.points) {
      const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
      if (x >= 0 && y >= 0 && x < distance.cols && y < distance.rows &&
          distance.at<float>(y, x) <= options.max_distance_px)
        ++near;
    }
    const bool outside =
        !line.points.empty() &&
        static_cast<float>(near) >= options.min_fraction * static_cast<float>(line.points.size());
    regions.push_back(outside ? Region::Outside : Region::Inside);
  }
  return regions;
}

}  // namespace suiboku
