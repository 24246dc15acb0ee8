#include "core/ink/brush_stroke.hpp"

#include <algorithm>
#include <cmath>

#include "core/strokes/thickness.hpp"

namespace suiboku {

std::vector<Eigen::Vector2f> resample_and_smooth(const Polyline2D& line, float step, float sigma) {
  std::vector<Eigen::Vector2f> pts = line.points;
  if (line.closed && pts.size() > 2) pts.push_back(pts.front());
  std::vector<Eigen::Vector2f> out;
  if (pts.empty()) return out;
  out.push_back(pts.front());
  float need = step;  // distance from here to the next sample
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Eigen::Vector2f a = pts[i - 1], d = pts[i] - pts[i - 1];
    const float len = d.norm();
    float pos = 0.0f;
    while (len - pos >= need) {
      pos += need;
      out.push_back(a + d * (pos / len));
      need = step;
    }
    need -= len - pos;
  }
  if ((out.back() - pts.back()).norm() > 1e-3f * step) out.push_back(pts.back());
  if (sigma <= 0.0f || out.size() < 3) return out;

  const int n = static_cast<int>(out.size());
  const int radius = static_cast<int>(std::ceil(3.0f * sigma / step));
  std::vector<float> g(static_cast<std::size_t>(2 * radius + 1));
  for (int k = -radius; k <= radius; ++k)
    g[static_cast<std::size_t>(k + radius)] = std::exp(-0.5f * std::pow(k * step / sigma, 2.0f));
  const bool loop = line.closed;
  std::vector<Eigen::Vector2f> smooth(out.size());
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2f sum = Eigen::Vector2f::Zero();
    float wsum = 0.0f;
    for (int k = -radius; k <= radius; ++k) {
      int j = i + k;
      Eigen::Vector2f q;
      if (loop) {
        q = out[static_cast<std::size_t>(((j % (n - 1)) + (n - 1)) % (n - 1))];
      } else if (j < 0) {
        q = 2.0f * out.front() - out[static_cast<std::size_t>(std::min(-j, n - 1))];
      } else if (j >= n) {
        q = 2.0f * out.back() - out[static_cast<std::size_t>(std::max(2 * (n - 1) - j, 0))];
      } else {
        q = out[static_cast<std::size_t>(j)];
      }
      const float w = g[static_cast<std::size_t>(k + radius)];
      sum += w * q;
      wsum += w;
    }
    smooth[static_cast<std::size_t>(i)] = sum / wsum;
  }
  if (!loop) smooth.front() = out.front(), smooth.back() = out.back();
  if (loop) smooth.back() = smooth.front();
  return smooth;
}

BrushStroke make_brush_stroke(const Stroke& stroke, const ImageToPaper& to_paper,
                              const BrushOptions& brush, const InkOptions& ink) {
  BrushStroke b;
  b.id = stroke.id;
  b.style = stroke.style;
  const std::vector<Eigen::Vector2f> px =
      resample_and_smooth(stroke.shape, brush.sample_step_px, brush.smoothing_px);
  b.centre_mm.reserve(px.size());
  for (const auto& p : px) b.centre_mm.push_back(to_paper.map(p));
  b.width_mm = stroke_thickness(static_cast<int>(px.size()), stroke.thickness);
  for (float& w : b.width_mm) w *= to_paper.scale_mm_per_px;
  b.tone = stroke_tone(b.centre_mm, b.width_mm, stroke.style, ink);
  if (stroke.style.ink == InkStyle::Kasure)
    b.dryness = kasure_degree(b.centre_mm, b.width_mm, stroke.style.dipped_ratio,
                              stroke.style.dip_time_s, ink);
  return b;
}

namespace {

// Whether the disc of radius r at p touches the ink of stroke `other`.
bool touches(const BrushStroke& other, const Eigen::Vector2f& p, float r) {
  for (std::size_t i = 0; i < other.centre_mm.size(); ++i)
    if ((other.centre_mm[i] - p).norm() < r + 0.5f * other.width_mm[i]) return true;
  return false;
}

// Drops samples from the front (or back) of `s` while its footprint there touches an earlier
// stroke: at most a third of the stroke, and no farther than twice its widest width (a stroke
// that runs along another is the artist's choice, not a joint).
void clear_end(BrushStroke& s, const std::vector<BrushStroke>& earlier, bool front, float tail) {
  const std::size_t n = s.centre_mm.size();
  float widest = 0.0f;
  for (const float w : s.width_mm) widest = std::max(widest, w);
  const auto at = [&](std::size_t k) { return front ? k : n - 1 - k; };
  const auto blocked = [&](std::size_t i) {
    // The droplet tail trails tail · width behind the first sample, along the stroke.
    const float reach = (front ? std::max(0.5f, tail) : 0.5f) * s.width_mm[i];
    return std::any_of(earlier.begin(), earlier.end(),
                       [&](const BrushStroke& e) { return touches(e, s.centre_mm[i], reach); });
  };
  std::size_t cut = 0;
  while (cut + 1 < n / 3 && blocked(at(cut)) &&
         (s.centre_mm[at(cut)] - s.centre_mm[at(0)]).norm() < 2.0f * widest)
    ++cut;
  if (cut + 1 >= n / 3 || (cut > 0 && blocked(at(cut)))) cut = 0;  // no clear end within reach
  if (cut == 0) return;
  const auto trim = [&](auto& v) {
    if (v.empty()) return;
    if (front)
      v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(cut));
    else
      v.resize(v.size() - cut);
  };
  trim(s.centre_mm);
  trim(s.width_mm);
  trim(s.tone);
  trim(s.dryness);
}

}  // namespace

std::vector<BrushStroke> brush_strokes(const StrokeSet& strokes, const ImageToPaper& to_paper,
                                       const BrushOptions& brush, const InkOptions& ink) {
  std::vector<BrushStroke> out;
  for (const Stroke& s : strokes.strokes) {
    if (!s.picked) continue;
    BrushStroke b = make_brush_stroke(s, to_paper, brush, ink);
    if (brush.clear_joints && !s.shape.closed && b.centre_mm.size() > 2) {
      clear_end(b, out, true, brush.droplet_tail);
      clear_end(b, out, false, brush.droplet_tail);
    }
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace suiboku
