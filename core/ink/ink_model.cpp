#include "core/ink/ink_model.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace suiboku {

float noutan_degree(float dipped_ratio, float dip_time_s, const InkOptions& o) {
  return dipped_ratio * (1.0f - std::exp(-o.c1 * dip_time_s));
}

float max_noutan_degree(const InkOptions& o) {
  return noutan_degree(kMaxDippedRatio, kMaxDipTime, o);
}

std::vector<float> kasure_degree(const std::vector<Eigen::Vector2f>& c, const std::vector<float>& t,
                                 float dipped_ratio, float dip_time_s, const InkOptions& o) {
  std::vector<float> d(c.size(), 0.0f);
  const float ink = 2.0f * dipped_ratio * (1.0f - std::exp(-o.c3 * dip_time_s));
  double area2 = 0.0;  // Σ (t_i + t_{i+1}) ‖C_i − C_{i+1}‖ = twice the area of the trapezoids
  for (std::size_t i = 1; i < c.size(); ++i) {
    area2 += (t[i - 1] + t[i]) * (c[i] - c[i - 1]).norm();
    d[i] = static_cast<float>(o.c2 * area2 / ink);
  }
  return d;
}

std::vector<float> stroke_tone(const std::vector<Eigen::Vector2f>& c, const std::vector<float>& t,
                               const StrokeStyle& style, const InkOptions& o) {
  const float mix = std::clamp(
      noutan_degree(style.dipped_ratio, style.dip_time_s, o) / max_noutan_degree(o), 0.0f, 1.0f);
  const float mixed = o.light_tone + (o.thick_tone - o.light_tone) * mix;
  std::vector<float> tone(c.size(), mixed);
  switch (style.ink) {
    case InkStyle::NoutanGradient: {
      // The thick ink at the tip is spent first: the tone decays to the light ink's.
      double area = 0.0;
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (i > 0) area += 0.5 * (t[i - 1] + t[i]) * (c[i] - c[i - 1]).norm();
        tone[i] = o.light_tone +
                  (mixed - o.light_tone) * static_cast<float>(std::exp(-area / o.spend_area_mm2));
      }
      break;
    }
    case InkStyle::NoutanThick:
      break;  // uniform mixed ink
    case InkStyle::NoutanLight:
      // Light ink only: a deeper, longer dip still soaks the brush a little darker.
      std::fill(tone.begin(), tone.end(), o.light_tone * (0.75f + 0.25f * mix));
      break;
    case InkStyle::Kasure:
      std::fill(tone.begin(), tone.end(), o.thick_tone);  // dry brush, thick ink
      break;
  }
  return tone;
}

std::vector<float> bristle_thresholds(std::uint64_t seed, const InkOptions& o) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> th(static_cast<std::size_t>(std::max(o.bristles, 1)));
  for (float& v : th) v = o.dry_onset + u(rng);
  return th;
}

}  // namespace suiboku
