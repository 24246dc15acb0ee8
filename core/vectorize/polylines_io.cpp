#include "core/vectorize/polylines_io.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/io/atomic_file.hpp"

namespace suiboku {

std::string polylines_to_json(const std::vector<Polyline2D>& polylines, int width, int height,
                              float mu) {
  nlohmann::json lines = nlohmann::json::array();
  for (const Polyline2D& p : polylines) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& q : p.points) pts.push_back({q.x(), q.y()});
    lines.push_back({{"closed", p.closed}, {"points", pts}});
  }
  nlohmann::json j{{"suiboku_polylines", 1},
                   {"width", width},
                   {"height", height},
                   {"mu", mu},
                   {"polylines", lines}};
  return j.dump() + "\n";
}

void save_polylines_json(const std::filesystem::path& path,
                         const std::vector<Polyline2D>& polylines, int width, int height,
                         float mu) {
  write_file_atomically(path, polylines_to_json(polylines, width, height, mu));
}

cv::Mat draw_polylines_coloured(const std::vector<Polyline2D>& polylines, int width, int height,
                                const std::vector<bool>* faded) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto to_cv = [](const Eigen::Vector2f& p) {
    // Pixel-centre coordinates to OpenCV's integer grid with 4 bits of sub-pixel precision.
    return cv::Point(static_cast<int>(std::lround((p.x() - 0.5f) * 16.0f)),
                     static_cast<int>(std::lround((p.y() - 0.5f) * 16.0f)));
  };
  for (std::size_t k = 0; k < polylines.size(); ++k) {
    const Polyline2D& line = polylines[k];
    if (line.points.empty()) continue;
    const double hue = std::fmod(static_cast<double>(k) * 0.618033988749895, 1.0) * 180.0;
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 230, 200)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    const bool light = faded && k < faded->size() && (*faded)[k];
    if (light)
      for (int i = 0; i < 3; ++i) c[i] = static_cast<uchar>(255 - (255 - c[i]) / 4);
    std::vector<cv::Point> pts;
    for (const auto& p : line.points) pts.push_back(to_cv(p));
    cv::polylines(img, pts, line.closed, cv::Scalar(c[0], c[1], c[2]), 2, cv::LINE_AA, 4);
    if (!line.closed && !light) {
      cv::circle(img, pts.front(), 2 * 16, cv::Scalar(40, 40, 40), cv::FILLED, cv::LINE_AA, 4);
      cv::circle(img, pts.back(), 2 * 16, cv::Scalar(40, 40, 40), cv::FILLED, cv::LINE_AA, 4);
    }
  }
  return img;
}

}  // namespace suiboku
