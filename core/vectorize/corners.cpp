#include "core/vectorize/corners.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace suiboku {
namespace {

// Index i of a chain of n points, wrapped (closed) or reflected through the end point (open:
// p_{−k} = 2 p_0 − p_k keeps the end tangent and adds no curvature).
Eigen::Vector2f sample(const std::vector<Eigen::Vector2f>& p, bool closed, int i) {
  const int n = static_cast<int>(p.size());
  if (closed) return p[static_cast<std::size_t>(((i % n) + n) % n)];
  if (i < 0) return 2.0f * p.front() - p[static_cast<std::size_t>(std::min(-i, n - 1))];
  if (i >= n) return 2.0f * p.back() - p[static_cast<std::size_t>(std::max(2 * (n - 1) - i, 0))];
  return p[static_cast<std::size_t>(i)];
}

}  // namespace

float corner_scale(int n) {
  return n < 100 ? 1.0f : n < 200 ? 2.0f : 3.0f;
}

Eigen::VectorXf chain_curvature(const std::vector<Eigen::Vector2f>& points, bool closed,
                                float sigma) {
  const int n = static_cast<int>(points.size());
  Eigen::VectorXf kappa = Eigen::VectorXf::Zero(n);
  if (n < 3) return kappa;
  const int radius = static_cast<int>(std::ceil(3.0f * sigma));
  // First and second derivatives of a Gaussian, made exact on the sampled kernel: d1 takes a
  // line's slope (Σ d1(t)·(−t) = 1), d2 ignores offsets and slopes (Σ d2 = 0) and takes a
  // parabola's second derivative (Σ d2(t)·t² = 2).
  std::vector<float> d1(static_cast<std::size_t>(2 * radius + 1)), d2(d1.size());
  const float s2 = sigma * sigma;
  double m1 = 0.0, sum2 = 0.0, m2 = 0.0;
  for (int t = -radius; t <= radius; ++t) {
    const float g = std::exp(-0.5f * static_cast<float>(t * t) / s2);
    d1[static_cast<std::size_t>(t + radius)] = -static_cast<float>(t) / s2 * g;
    d2[static_cast<std::size_t>(t + radius)] =
        (static_cast<float>(t * t) / (s2 * s2) - 1.0f / s2) * g;
    m1 += -static_cast<double>(t) * d1[static_cast<std::size_t>(t + radius)];
    sum2 += d2[static_cast<std::size_t>(t + radius)];
  }
  for (int t = -radius; t <= radius; ++t) {
    float& v = d2[static_cast<std::size_t>(t + radius)];
    v -= static_cast<float>(sum2 / (2 * radius + 1));
    m2 += static_cast<double>(v) * t * t;
  }
  for (float& v : d1) v = static_cast<float>(v / m1);
  for (float& v : d2) v = static_cast<float>(2.0 * v / m2);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2f v1 = Eigen::Vector2f::Zero(), v2 = Eigen::Vector2f::Zero();
    for (int t = -radius; t <= radius; ++t) {
      // Convolution: (p * g')(i) = Σ p(i − t) g'(t).
      // Positions relative to the point itself, so that large coordinates cost no precision.
      const Eigen::Vector2f q = sample(points, closed, i - t) - points[static_cast<std::size_t>(i)];
      v1 += d1[static_cast<std::size_t>(t + radius)] * q;
      v2 += d2[static_cast<std::size_t>(t + radius)] * q;
    }
    const float speed = v1.norm();
    kappa[i] = speed > 1e-6f ? (v1.x() * v2.y() - v1.y() * v2.x()) / (speed * speed * speed) : 0.0f;
  }
  return kappa;
}

std::vector<CornerCandidate> corner_candidates(const std::vector<Eigen::Vector2f>& points,
                                               bool closed, const CornerOptions& options) {
  const int n = static_cast<int>(points.size());
  std::vector<CornerCandidate> out;
  if (n < 5) return out;
  const float sigma = corner_scale(n);
  const Eigen::VectorXf k = chain_curvature(points, closed, sigma).cwiseAbs();
  const auto at = [&](int i) { return k[closed ? ((i % n) + n) % n : i]; };
  const int margin = closed ? 0 : options.min_spacing_px;
  const int arm = std::max(static_cast<int>(std::lround(3.0f * sigma)), options.min_spacing_px);

  // Step 2: local maxima of |κ| (a plateau counts once, at its first point).
  std::vector<CornerCandidate> cands;
  for (int i = margin; i < n - margin; ++i) {
    if (!closed && (i == 0 || i == n - 1)) continue;
    if (!(at(i) > at(i - 1) && at(i) >= at(i + 1))) continue;
    // Region of support: down to the nearest minimum on each side.
    int left = i, right = i;
    const int limit = closed ? n - 1 : n;
    while ((closed || left > 0) && i - left < limit && at(left - 1) <= at(left)) --left;
    while ((closed || right < n - 1) && right - i < limit && at(right + 1) <= at(right)) ++right;
    double sum = 0.0;
    for (int j = left; j <= right; ++j) sum += at(j);
    CornerCandidate c;
    c.index = i;
    c.abs_curvature = at(i);
    c.support_mean = static_cast<float>(sum / (right - left + 1));
    const Eigen::Vector2f p = points[static_cast<std::size_t>(i)];
    // Chords to the region's ends, but at least `arm` points long: a region between two pixel
    // steps is too short to measure an angle on.
    int a_end = std::min(left, i - arm), b_end = std::max(right, i + arm);
    if (!closed) a_end = std::max(a_end, 0), b_end = std::min(b_end, n - 1);
    const Eigen::Vector2f a = sample(points, closed, a_end) - p,
                          b = sample(points, closed, b_end) - p;
    const float cosang = a.norm() > 0 && b.norm() > 0 ? a.normalized().dot(b.normalized()) : -1.0f;
    c.angle_deg = std::acos(std::clamp(cosang, -1.0f, 1.0f)) * 180.0f / std::numbers::pi_v<float>;
    // Step 4: a false corner on a nearly straight stretch.
    if (c.angle_deg > options.max_angle_deg) continue;
    cands.push_back(c);
  }

  // Spacing: the sharpest first; a candidate too near one already kept is dropped.
  std::vector<std::size_t> order(cands.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return cands[a].abs_curvature > cands[b].abs_curvature;
  });
  for (const std::size_t i : order) {
    const bool crowded = std::any_of(out.begin(), out.end(), [&](const CornerCandidate& kept) {
      int d = std::abs(kept.index - cands[i].index);
      if (closed) d = std::min(d, n - d);
      return d < options.min_spacing_px;
    });
    if (!crowded) out.push_back(cands[i]);
  }
  std::sort(out.begin(), out.end(),
            [](const CornerCandidate& a, const CornerCandidate& b) { return a.index < b.index; });
  return out;
}

std::vector<int> select_corners(const std::vector<CornerCandidate>& candidates, float mu) {
  std::vector<int> corners;
  for (const CornerCandidate& c : candidates)
    if (c.abs_curvature >= mu / 100.0f * c.support_mean) corners.push_back(c.index);
  return corners;
}

}  // namespace suiboku
