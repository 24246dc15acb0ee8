#include "core/ink/paper.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/base/error.hpp"

namespace suiboku {

ImageToPaper fit_image_to_paper(int width_px, int height_px, const PaperLayout& paper) {
  if (width_px <= 0 || height_px <= 0) throw Error("the image to place on the paper is empty");
  return fit_frame_to_paper({{0.5 * width_px, 0.5 * height_px}, {0.5 * width_px, 0.5 * height_px}},
                            paper);
}

ImageToPaper fit_frame_to_paper(const PaintingFrame& frame, const PaperLayout& paper) {
  const float w = paper.width_mm - 2.0f * paper.margin_mm,
              h = paper.height_mm - 2.0f * paper.margin_mm;
  if (!(w > 0.0f && h > 0.0f)) throw Error("the paper's margins leave no room to paint");
  ImageToPaper m;
  const Eigen::Vector2f half = frame.half_extent_px.cast<float>();
  m.scale_mm_per_px = std::min(0.5f * w / half.x(), 0.5f * h / half.y());
  m.offset_mm = Eigen::Vector2f(0.5f * paper.width_mm, 0.5f * paper.height_mm) -
                m.scale_mm_per_px * frame.centre_px.cast<float>();
  return m;
}

cv::Size paper_pixels(const PaperLayout& paper, float dpi) {
  const float px_per_mm = dpi / 25.4f;
  return {std::max(1, static_cast<int>(std::lround(paper.width_mm * px_per_mm))),
          std::max(1, static_cast<int>(std::lround(paper.height_mm * px_per_mm)))};
}

cv::Mat rice_paper_texture(const PaperLayout& paper, float dpi, std::uint64_t seed) {
  const cv::Size size = paper_pixels(paper, dpi);
  const float px_per_mm = dpi / 25.4f;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);

  // Mottling: value noise on a 3 mm grid, bilinear, ±2 %.
  const float cell_mm = 3.0f;
  const int gw = static_cast<int>(std::ceil(paper.width_mm / cell_mm)) + 2;
  const int gh = static_cast<int>(std::ceil(paper.height_mm / cell_mm)) + 2;
  cv::Mat grid(gh, gw, CV_32FC1);
  for (int y = 0; y < gh; ++y)
    for (int x = 0; x < gw; ++x) grid.at<float>(y, x) = 0.98f + 0.04f * u(rng);
  cv::Mat texture;
  cv::Mat map_x(size, CV_32FC1), map_y(size, CV_32FC1);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      map_x.at<float>(y, x) = (static_cast<float>(x) + 0.5f) / px_per_mm / cell_mm;
      map_y.at<float>(y, x) = (static_cast<float>(y) + 0.5f) / px_per_mm / cell_mm;
    }
  cv::remap(grid, texture, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);

  // Fibres: gently curved strands 2–12 mm long, a little darker or lighter than the paper.
  const int fibres = static_cast<int>(paper.width_mm * paper.height_mm / 25.0f);
  const int thickness = std::max(1, static_cast<int>(std::lround(0.06f * px_per_mm)));
  for (int f = 0; f < fibres; ++f) {
    Eigen::Vector2f p(u(rng) * paper.width_mm, u(rng) * paper.height_mm);
    float angle = u(rng) * 6.2831853f;
    const float length = 2.0f + 10.0f * u(rng), bend = (u(rng) - 0.5f) * 0.3f;
    const float shade = u(rng) < 0.7f ? 0.965f : 1.015f;
    std::vector<cv::Point> pts;
    for (float s = 0.0f; s <= length; s += 0.5f) {
      pts.emplace_back(static_cast<int>(std::lround(p.x() * px_per_mm * 16.0f)),
                       static_cast<int>(std::lround(p.y() * px_per_mm * 16.0f)));
      angle += bend * 0.5f;
      p += 0.5f * Eigen::Vector2f(std::cos(angle), std::sin(angle));
    }
    cv::polylines(texture, pts, false, cv::Scalar(shade), thickness, cv::LINE_AA, 4);
  }
  return texture;
}

}  // namespace suiboku
