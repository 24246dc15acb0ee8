#include "core/lines/raster.hpp"

#include <algorithm>
#include <cmath>

namespace suiboku {

void draw_segment(cv::Mat& image, const Eigen::Vector2f& a, const Eigen::Vector2f& b, float width,
                  float ink_a, float ink_b) {
  const float hw = 0.5f * width;
  const float reach = hw + 0.5f;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x(), b.x()) - reach)));
  const int x1 =
      std::min(image.cols - 1, static_cast<int>(std::ceil(std::max(a.x(), b.x()) + reach)));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y(), b.y()) - reach)));
  const int y1 =
      std::min(image.rows - 1, static_cast<int>(std::ceil(std::max(a.y(), b.y()) + reach)));
  if (x0 > x1 || y0 > y1) return;
  const Eigen::Vector2f d = b - a;
  const float len2 = d.squaredNorm();
  const float inv_len2 = len2 > 0.0f ? 1.0f / len2 : 0.0f;
  for (int y = y0; y <= y1; ++y) {
    unsigned char* row = image.ptr<unsigned char>(y);
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2f p(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      const float t = std::clamp((p - a).dot(d) * inv_len2, 0.0f, 1.0f);
      const float dist = (p - (a + t * d)).norm();
      const float coverage = std::clamp(reach - dist, 0.0f, 1.0f);
      if (coverage <= 0.0f) continue;
      const float ink = coverage * (ink_a + t * (ink_b - ink_a));
      const auto value = static_cast<unsigned char>(std::lround(255.0f * (1.0f - ink)));
      row[x] = std::min(row[x], value);
    }
  }
}

cv::Mat render_lines(const LineSet& lines, int width, int height, const RasterOptions& options) {
  cv::Mat image(height, width, CV_8UC1, cv::Scalar(255));
  // Hidden pieces first, so visible ink always lies on top.
  for (int pass = 0; pass < 2; ++pass) {
    const bool visible_pass = pass == 1;
    if (!visible_pass && !options.draw_hidden) continue;
    for (const Polyline& line : lines.polylines) {
      if (line.visible != visible_pass) continue;
      const float w = visible_pass ? options.width_px[static_cast<std::size_t>(line.type)] : 1.0f;
      const float scale = visible_pass ? 1.0f : 1.0f - options.hidden_gray;
      const std::size_t n = line.image.size();
      const std::size_t nseg = line.closed ? n : n - 1;
      for (std::size_t i = 0; n >= 2 && i < nseg; ++i) {
        const std::size_t j = (i + 1) % n;
        draw_segment(image, line.image[i], line.image[j], w, scale * line.strength[i],
                     scale * line.strength[j]);
      }
    }
  }
  return image;
}

}  // namespace suiboku
