#include "core/ink/ink_painting.hpp"

#include <algorithm>
#include <cmath>

namespace suiboku {

InkRenderer::InkRenderer(const PaintingOptions& options)
    : options_(options), px_per_mm_(options.dpi / 25.4f) {
  const cv::Mat texture = rice_paper_texture(options.paper, options.dpi, options.seed);
  paper_.create(texture.size(), CV_8UC3);
  for (int y = 0; y < texture.rows; ++y)
    for (int x = 0; x < texture.cols; ++x) {
      const float t = texture.at<float>(y, x);
      cv::Vec3b& p = paper_.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) p[c] = cv::saturate_cast<uchar>(options.paper_bgr[c] * t);
    }
}

cv::Mat InkRenderer::render(const std::vector<BrushStroke>& strokes) const {
  cv::Mat canvas = paper_.clone();
  for (const BrushStroke& s : strokes) paint(s, canvas);
  return canvas;
}

void InkRenderer::paint(const BrushStroke& s, cv::Mat& canvas) const {
  const std::size_t n = s.centre_mm.size();
  if (n == 0) return;
  // Samples in pixels, with the droplet's tail as a cone before the first one.
  std::vector<Eigen::Vector2f> p;
  std::vector<float> r, tone, dry;
  p.reserve(n + 1);
  const bool kasure = !s.dryness.empty();
  if (n >= 2) {
    const Eigen::Vector2f t = (s.centre_mm[1] - s.centre_mm[0]).normalized();
    if (t.allFinite()) {
      p.push_back((s.centre_mm[0] - t * options_.droplet_tail * s.width_mm[0]) * px_per_mm_);
      r.push_back(0.0f);
      tone.push_back(s.tone[0]);
      dry.push_back(kasure ? s.dryness[0] : 0.0f);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    p.push_back(s.centre_mm[i] * px_per_mm_);
    r.push_back(0.5f * s.width_mm[i] * px_per_mm_);
    tone.push_back(s.tone[i]);
    dry.push_back(kasure ? s.dryness[i] : 0.0f);
  }
  // Thin the samples to steps of about a radius: the centre line is smooth, and fewer, longer
  // segments overdraw far less.
  std::vector<std::size_t> keep{0};
  for (std::size_t i = 1; i + 1 < p.size(); ++i)
    if ((p[i] - p[keep.back()]).norm() >= std::clamp(r[i], 1.0f, 6.0f)) keep.push_back(i);
  if (p.size() > 1) keep.push_back(p.size() - 1);

  // The stroke's box, and its own ink buffer: segments of one stroke take the max, so joints do
  // not darken.
  float rmax = 0.0f;
  Eigen::Vector2f lo = p[0], hi = p[0];
  for (std::size_t i = 0; i < p.size(); ++i) {
    lo = lo.cwiseMin(p[i]);
    hi = hi.cwiseMax(p[i]);
    rmax = std::max(rmax, r[i]);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(lo.x() - rmax - 1.0f)));
  const int y0 = std::max(0, static_cast<int>(std::floor(lo.y() - rmax - 1.0f)));
  const int x1 = std::min(canvas.cols - 1, static_cast<int>(std::ceil(hi.x() + rmax + 1.0f)));
  const int y1 = std::min(canvas.rows - 1, static_cast<int>(std::ceil(hi.y() + rmax + 1.0f)));
  if (x0 > x1 || y0 > y1) return;
  const int bw = x1 - x0 + 1, bh = y1 - y0 + 1;
  ink_.assign(static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh), 0.0f);

  const std::vector<float> thresholds =
      kasure ? bristle_thresholds(options_.seed ^ (s.id * 0x9E3779B97F4A7C15ULL))
             : std::vector<float>{};
  const int bristles = static_cast<int>(thresholds.size());
  for (std::size_t k = 0; k + 1 < keep.size() || keep.size() == 1; ++k) {
    const std::size_t ia = keep[k], ib = keep.size() == 1 ? keep[k] : keep[k + 1];
    const Eigen::Vector2f a = p[ia], b = p[ib], ab = b - a;
    const float len2 = ab.squaredNorm();
    const float ra = r[ia], rb = r[ib], reach = std::max(ra, rb) + 1.0f;
    const int sx0 = std::max(x0, static_cast<int>(std::floor(std::min(a.x(), b.x()) - reach)));
    const int sy0 = std::max(y0, static_cast<int>(std::floor(std::min(a.y(), b.y()) - reach)));
    const int sx1 = std::min(x1, static_cast<int>(std::ceil(std::max(a.x(), b.x()) + reach)));
    const int sy1 = std::min(y1, static_cast<int>(std::ceil(std::max(a.y(), b.y()) + reach)));
    for (int y = sy0; y <= sy1; ++y) {
      float* row = ink_.data() + static_cast<std::size_t>(y - y0) * static_cast<std::size_t>(bw);
      for (int x = sx0; x <= sx1; ++x) {
        const Eigen::Vector2f q(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        const Eigen::Vector2f aq = q - a;
        const float u = len2 > 0.0f ? std::clamp(aq.dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
        const Eigen::Vector2f foot = a + u * ab;
        const float d = (q - foot).norm();
        const float radius = ra + u * (rb - ra);
        const float cover = std::clamp(radius - d + 0.5f, 0.0f, 1.0f);
        if (cover <= 0.0f) continue;
        float value = cover * (tone[ia] + u * (tone[ib] - tone[ia]));
        if (bristles > 0 && radius > 0.0f) {
          // Which bristle paints this pixel: the signed offset across the stroke, measured
          // square to the segment (not to its nearest point) so the lanes run on through joints.
          const float across_px =
              len2 > 0.0f ? (ab.x() * aq.y() - ab.y() * aq.x()) / std::sqrt(len2) : d;
          const float across = std::clamp(across_px / radius, -1.0f, 0.999f);
          const int bristle =
              static_cast<int>((across + 1.0f) * 0.5f * static_cast<float>(bristles));
          const float dryness = dry[ia] + u * (dry[ib] - dry[ia]);
          value *= std::clamp(
              (thresholds[static_cast<std::size_t>(bristle)] - dryness) * 20.0f + 0.5f, 0.0f, 1.0f);
        }
        float& cell = row[x - x0];
        cell = std::max(cell, value);
      }
    }
    if (keep.size() == 1) break;
  }
  // Lay the stroke's ink over the canvas.
  for (int y = y0; y <= y1; ++y) {
    const float* row =
        ink_.data() + static_cast<std::size_t>(y - y0) * static_cast<std::size_t>(bw);
    cv::Vec3b* out = canvas.ptr<cv::Vec3b>(y);
    for (int x = x0; x <= x1; ++x) {
      const float a = row[x - x0];
      if (a <= 0.0f) continue;
      cv::Vec3b& px = out[x];
      for (int c = 0; c < 3; ++c)
        px[c] = cv::saturate_cast<uchar>(px[c] + a * (options_.ink_bgr[c] - px[c]));
    }
  }
}

cv::Mat render_painting(const std::vector<BrushStroke>& strokes, const PaintingOptions& options) {
  return InkRenderer(options).render(strokes);
}

}  // namespace suiboku
