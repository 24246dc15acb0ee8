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

namespace {

// A stroke's samples in pixels, the droplet's tail as a cone before the first one.
struct PixelSamples {
  std::vector<Eigen::Vector2f> p;
  std::vector<float> r, tone, dry;
  void add(const Eigen::Vector2f& at, float radius, float t, float d) {
    p.push_back(at);
    r.push_back(radius);
    tone.push_back(t);
    dry.push_back(d);
  }
};

PixelSamples pixel_samples(const BrushStroke& s, float px_per_mm, float droplet_tail) {
  const std::size_t n = s.centre_mm.size();
  const bool kasure = !s.dryness.empty();
  PixelSamples ps;
  ps.p.reserve(n + 1);
  if (n >= 2 && s.tail_mm.empty()) {
    const Eigen::Vector2f t = (s.centre_mm[1] - s.centre_mm[0]).normalized();
    if (t.allFinite())
      ps.add((s.centre_mm[0] - t * droplet_tail * s.width_mm[0]) * px_per_mm, 0.0f, s.tone[0],
             kasure ? s.dryness[0] : 0.0f);
  }
  for (std::size_t i = 0; i < n; ++i)
    ps.add(s.centre_mm[i] * px_per_mm, 0.5f * s.width_mm[i] * px_per_mm, s.tone[i],
           kasure ? s.dryness[i] : 0.0f);
  return ps;
}

// Per-sample tails (BrushStroke::tail_mm) at the kept samples: pairs (the sample's disc, the tail's
// tip of no width), segments 2k → 2k + 1; about every half radius (the last always).
PixelSamples tail_samples(const BrushStroke& s, const PixelSamples& ps,
                          const std::vector<std::size_t>& keep, float px_per_mm) {
  PixelSamples tails;
  for (const std::size_t i : keep) {
    if (i >= s.tail_mm.size() || s.tail_mm[i].squaredNorm() < 1e-8f) continue;
    const bool last = i == keep.back();
    if (!last && !tails.p.empty() &&
        (ps.p[i] - tails.p[tails.p.size() - 2]).norm() < std::max(0.5f * ps.r[i], 1.0f))
      continue;
    tails.add(ps.p[i], ps.r[i], ps.tone[i], ps.dry[i]);
    tails.add(ps.p[i] + s.tail_mm[i] * px_per_mm, 0.0f, ps.tone[i], ps.dry[i]);
  }
  return tails;
}

// Thin the samples to steps of about a radius: the centre line is smooth, and fewer, longer
// segments overdraw far less.
std::vector<std::size_t> thinned(const PixelSamples& ps) {
  std::vector<std::size_t> keep{0};
  for (std::size_t i = 1; i + 1 < ps.p.size(); ++i)
    if ((ps.p[i] - ps.p[keep.back()]).norm() >= std::clamp(ps.r[i], 1.0f, 6.0f)) keep.push_back(i);
  if (ps.p.size() > 1) keep.push_back(ps.p.size() - 1);
  return keep;
}

// The stroke's pixel box on the canvas (inclusive; empty when x0 > x1 or y0 > y1).
struct PixelBox {
  int x0, y0, x1, y1;
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

PixelBox stroke_box(const PixelSamples& ps, const cv::Mat& canvas) {
  float rmax = 0.0f;
  Eigen::Vector2f lo = ps.p[0], hi = ps.p[0];
  for (std::size_t i = 0; i < ps.p.size(); ++i) {
    lo = lo.cwiseMin(ps.p[i]);
    hi = hi.cwiseMax(ps.p[i]);
    rmax = std::max(rmax, ps.r[i]);
  }
  return {std::max(0, static_cast<int>(std::floor(lo.x() - rmax - 1.0f))),
          std::max(0, static_cast<int>(std::floor(lo.y() - rmax - 1.0f))),
          std::min(canvas.cols - 1, static_cast<int>(std::ceil(hi.x() + rmax + 1.0f))),
          std::min(canvas.rows - 1, static_cast<int>(std::ceil(hi.y() + rmax + 1.0f)))};
}

// The segment from sample ia to ib into the stroke's ink buffer (max, so joints do not darken);
// Kasure's bristles (`thresholds`) leave dry lanes where the dryness passes their threshold.
void stamp_segment(const PixelSamples& ps, std::size_t ia, std::size_t ib, const PixelBox& box,
                   const std::vector<float>& thresholds, std::vector<float>& ink) {
  const int bristles = static_cast<int>(thresholds.size());
  const Eigen::Vector2f a = ps.p[ia], b = ps.p[ib], ab = b - a;
  const float len2 = ab.squaredNorm();
  const float ra = ps.r[ia], rb = ps.r[ib], reach = std::max(ra, rb) + 1.0f;
  const int sx0 = std::max(box.x0, static_cast<int>(std::floor(std::min(a.x(), b.x()) - reach)));
  const int sy0 = std::max(box.y0, static_cast<int>(std::floor(std::min(a.y(), b.y()) - reach)));
  const int sx1 = std::min(box.x1, static_cast<int>(std::ceil(std::max(a.x(), b.x()) + reach)));
  const int sy1 = std::min(box.y1, static_cast<int>(std::ceil(std::max(a.y(), b.y()) + reach)));
  for (int y = sy0; y <= sy1; ++y) {
    float* row =
        ink.data() + static_cast<std::size_t>(y - box.y0) * static_cast<std::size_t>(box.width());
    for (int x = sx0; x <= sx1; ++x) {
      const Eigen::Vector2f q(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      const Eigen::Vector2f aq = q - a;
      const float u = len2 > 0.0f ? std::clamp(aq.dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
      const Eigen::Vector2f foot = a + u * ab;
      const float d = (q - foot).norm();
      const float radius = ra + u * (rb - ra);
      const float cover = std::clamp(radius - d + 0.5f, 0.0f, 1.0f);
      if (cover <= 0.0f) continue;
      float value = cover * (ps.tone[ia] + u * (ps.tone[ib] - ps.tone[ia]));
      if (bristles > 0 && radius > 0.0f) {
        // Which bristle paints this pixel: the signed offset across the stroke, measured
        // square to the segment (not to its nearest point) so the lanes run on through joints.
        const float across_px =
            len2 > 0.0f ? (ab.x() * aq.y() - ab.y() * aq.x()) / std::sqrt(len2) : d;
        const float across = std::clamp(across_px / radius, -1.0f, 0.999f);
        const int bristle = static_cast<int>((across + 1.0f) * 0.5f * static_cast<float>(bristles));
        const float dryness = ps.dry[ia] + u * (ps.dry[ib] - ps.dry[ia]);
        value *= std::clamp(
            (thresholds[static_cast<std::size_t>(bristle)] - dryness) * 20.0f + 0.5f, 0.0f, 1.0f);
      }
      float& cell = row[x - box.x0];
      cell = std::max(cell, value);
    }
  }
}

// Lay the stroke's ink over the canvas.
void lay_ink(const std::vector<float>& ink, const PixelBox& box, const cv::Vec3f& ink_bgr,
             cv::Mat& canvas) {
  for (int y = box.y0; y <= box.y1; ++y) {
    const float* row =
        ink.data() + static_cast<std::size_t>(y - box.y0) * static_cast<std::size_t>(box.width());
    cv::Vec3b* out = canvas.ptr<cv::Vec3b>(y);
    for (int x = box.x0; x <= box.x1; ++x) {
      const float a = row[x - box.x0];
      if (a <= 0.0f) continue;
      cv::Vec3b& px = out[x];
      for (int c = 0; c < 3; ++c)
        px[c] = cv::saturate_cast<uchar>(px[c] + a * (ink_bgr[c] - px[c]));
    }
  }
}

}  // namespace

void InkRenderer::paint(const BrushStroke& s, cv::Mat& canvas) const {
  if (s.centre_mm.empty()) return;
  const PixelSamples ps = pixel_samples(s, px_per_mm_, options_.droplet_tail);
  const std::vector<std::size_t> keep = thinned(ps);
  const PixelSamples tails = tail_samples(s, ps, keep, px_per_mm_);
  PixelBox box = stroke_box(ps, canvas);
  if (!tails.p.empty()) {
    const PixelBox t = stroke_box(tails, canvas);
    box = {std::min(box.x0, t.x0), std::min(box.y0, t.y0), std::max(box.x1, t.x1),
           std::max(box.y1, t.y1)};
  }
  if (box.x0 > box.x1 || box.y0 > box.y1) return;
  // The stroke's own ink buffer: segments of one stroke take the max, so joints do not darken.
  ink_.assign(static_cast<std::size_t>(box.width()) * static_cast<std::size_t>(box.height()), 0.0f);
  const std::vector<float> thresholds =
      s.dryness.empty() ? std::vector<float>{}
                        : bristle_thresholds(options_.seed ^ (s.id * 0x9E3779B97F4A7C15ULL));
  if (keep.size() == 1) stamp_segment(ps, keep[0], keep[0], box, thresholds, ink_);
  for (std::size_t k = 0; k + 1 < keep.size(); ++k)
    stamp_segment(ps, keep[k], keep[k + 1], box, thresholds, ink_);
  for (std::size_t k = 0; k + 1 < tails.p.size(); k += 2)
    stamp_segment(tails, k, k + 1, box, thresholds, ink_);
  lay_ink(ink_, box, options_.ink_bgr, canvas);
}

cv::Mat render_painting(const std::vector<BrushStroke>& strokes, const PaintingOptions& options) {
  return InkRenderer(options).render(strokes);
}

}  // namespace suiboku
