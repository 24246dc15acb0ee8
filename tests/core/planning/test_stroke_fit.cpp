#include "core/planning/stroke_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/base/error.hpp"
#include "core/strokes/thickness.hpp"

using namespace suiboku;

namespace {

struct Noisy {
  Polyline2D shape;                    // what the vectorizer would give: noisy, on pixel centres
  std::vector<Eigen::Vector2d> truth;  // the curve without noise, densely
};

Noisy noisy_curve(int which, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.8);
  Noisy n;
  for (int i = 0; i <= 600; ++i) {
    const double s = i / 600.0;
    Eigen::Vector2d p;
    // Bends of 6–15 px radius: where a plain B-spline on the points cuts corners.
    if (which == 0) {
      p = {20.0 + 300.0 * s, 150.0 + 30.0 * std::sin(300.0 * s / 15.0)};
    } else if (which == 1) {  // a rounded square (superellipse)
      const double a = 4.5 * s, c = std::cos(a), d = std::sin(a);
      p = {200.0 + 90.0 * std::copysign(std::pow(std::abs(c), 0.7), c),
           200.0 + 90.0 * std::copysign(std::pow(std::abs(d), 0.7), d)};
    } else {
      p = {20.0 + 260.0 * s, 100.0 + 25.0 * std::sin(s * 20.0) + 12.0 * std::cos(s * 47.0)};
    }
    n.truth.push_back(p);
    if (i % 2 == 0) {
      const Eigen::Vector2d q = p + Eigen::Vector2d(noise(rng), noise(rng));
      n.shape.points.emplace_back(static_cast<float>(std::floor(q.x()) + 0.5),
                                  static_cast<float>(std::floor(q.y()) + 0.5));
    }
  }
  return n;
}

// Angle of contingence at the truth's turning points (local maxima of its turning over ±h of
// arc): the turn between the chords to ±h along each curve, compared; mean absolute error.
double turning_point_error(const std::vector<Eigen::Vector2d>& curve,
                           const std::vector<Eigen::Vector2d>& truth, double h) {
  const auto cumulative = [](const std::vector<Eigen::Vector2d>& p) {
    std::vector<double> c(p.size(), 0.0);
    for (std::size_t i = 1; i < p.size(); ++i) c[i] = c[i - 1] + (p[i] - p[i - 1]).norm();
    return c;
  };
  const auto at_arc = [](const std::vector<Eigen::Vector2d>& p, const std::vector<double>& c,
                         double s) {
    s = std::clamp(s, 0.0, c.back());
    const std::size_t j =
        std::min<std::size_t>(std::lower_bound(c.begin(), c.end(), s) - c.begin(), p.size() - 1);
    return p[j];
  };
  const auto turn = [&](const std::vector<Eigen::Vector2d>& p, const std::vector<double>& c,
                        double s) {
    const Eigen::Vector2d a = at_arc(p, c, s - h), b = at_arc(p, c, s), d = at_arc(p, c, s + h);
    const Eigen::Vector2d u = b - a, v = d - b;
    return std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
  };
  const std::vector<double> ct = cumulative(truth), cc = cumulative(curve);
  std::vector<double> turns;
  for (double s = h; s < ct.back() - h; s += 1.0) turns.push_back(turn(truth, ct, s));
  double error = 0.0;
  int count = 0;
  for (std::size_t i = 1; i + 1 < turns.size(); ++i) {
    if (!(std::abs(turns[i]) > std::abs(turns[i - 1]) &&
          std::abs(turns[i]) >= std::abs(turns[i + 1])))
      continue;
    if (std::abs(turns[i]) < 0.05) continue;  // not a turning point
    const double s = h + static_cast<double>(i);
    // The same place on the curve: its nearest point to the truth's.
    const Eigen::Vector2d q = at_arc(truth, ct, s);
    std::size_t best = 0;
    for (std::size_t k = 0; k < curve.size(); ++k)
      if ((curve[k] - q).norm() < (curve[best] - q).norm()) best = k;
    error += std::abs(turn(curve, cc, cc[best]) - turns[i]);
    ++count;
  }
  return count ? error / count : 0.0;
}

}  // namespace

TEST(StrokeFit, BasisIsAPartitionOfUnityAndInterpolatesTheEnds) {
  for (const int m : {4, 5, 9, 20})
    for (double t = 0.0; t <= 1.0; t += 0.01) {
      const BasisAt b = cubic_basis(m, t);
      double sum = 0.0, d1 = 0.0, d2 = 0.0;
      for (int j = 0; j < 4; ++j) sum += b.n[j], d1 += b.d1[j], d2 += b.d2[j];
      EXPECT_NEAR(sum, 1.0, 1e-12);
      EXPECT_NEAR(d1, 0.0, 1e-9);
      EXPECT_NEAR(d2, 0.0, 1e-7);
      EXPECT_GE(b.first, 0);
      EXPECT_LE(b.first + 3, m - 1);
    }
  BSpline2 s;
  for (int j = 0; j < 6; ++j) s.control.emplace_back(j * 10.0, (j % 2) * 5.0);
  EXPECT_LT((s.at(0.0) - s.control.front()).norm(), 1e-12);
  EXPECT_LT((s.at(1.0) - s.control.back()).norm(), 1e-12);
  // The derivative agrees with a finite difference.
  const double h = 1e-6;
  for (const double t : {0.1, 0.37, 0.5, 0.93})
    EXPECT_LT((s.d1(t) - (s.at(t + h) - s.at(t - h)) / (2 * h)).norm(), 1e-4);
}

TEST(StrokeFit, OptimizedSplineBeatsThePlainFitWithTheSameControlPoints) {
  // Three curve families, three control-point densities (the default and either side of it).
  double sum_before = 0.0, sum_after = 0.0;
  for (const double spacing : {24.0, 32.0, 40.0})
    for (const int which : {0, 1, 2}) {
      const Noisy n = noisy_curve(which, 11u + static_cast<unsigned>(which));
      StrokeFitOptions o;
      o.control_spacing_px = spacing;
      o.turn_per_point_rad = spacing / 54.0;
      const StrokeFit fit = fit_stroke(n.shape, Thickness{}, o);
      ASSERT_EQ(fit.spline.control.size(), fit.initial.control.size());
      std::vector<Eigen::Vector2d> pts;
      for (const auto& p : n.shape.points) pts.push_back(p.cast<double>());
      const CurveDistance before = curve_distance(fit.initial, pts),
                          after = curve_distance(fit.spline, pts);
      const double ce_before =
                       turning_point_error(sample_by_arc_length(fit.initial, 0.5), n.truth, 8.0),
                   ce_after =
                       turning_point_error(sample_by_arc_length(fit.spline, 0.5), n.truth, 8.0);
      std::cout << "curve " << which << " spacing " << spacing << ": m "
                << fit.spline.control.size() << " mean distance " << before.mean << " -> "
                << after.mean << " (hausdorff " << before.hausdorff << " -> " << after.hausdorff
                << "), contingence error " << ce_before << " -> " << ce_after << '\n';
      EXPECT_LT(after.mean, before.mean) << "curve " << which << " spacing " << spacing;
      EXPECT_LT(after.hausdorff, before.hausdorff) << "curve " << which << " spacing " << spacing;
      // Never worse than noise level at any turning point set (the rounded square's bends are so
      // gentle that the plain spline is already within 0.06 rad) …
      EXPECT_LT(ce_after, ce_before + 0.01) << "curve " << which << " spacing " << spacing;
      sum_before += ce_before;
      sum_after += ce_after;
      // Samples every 2 px of arc, Eq. 3 thickness on them.
      EXPECT_EQ(fit.thickness.size(), fit.samples.size());
      double l = 0.0;
      for (std::size_t i = 1; i < fit.samples.size(); ++i)
        l += (fit.samples[i] - fit.samples[i - 1]).norm();
      EXPECT_NEAR(static_cast<double>(fit.samples.size() - 1) * 2.0, l,
                  0.02 * l);  // chords of tight bends
    }
  // … and clearly better over all of them.
  EXPECT_LT(sum_after, 0.7 * sum_before);
}

// Arc length, checked against geometry: a clamped B-spline on collinear control points is the
// segment between its ends; one on a fine polygon of a circle is close to the circumference; and
// sampling covers exactly that length.
TEST(StrokeFit, ArcLengthIsTheCurvesLengthBeforeAnySampleIsMade) {
  BSpline2 line;
  for (int i = 0; i <= 6; ++i) line.control.emplace_back(10.0 * i, 5.0 * i);
  EXPECT_NEAR(arc_length(line), std::hypot(60.0, 30.0), 1e-6);

  BSpline2 circle;
  const double r = 50.0;
  for (int i = 0; i <= 360; ++i)
    circle.control.emplace_back(r * std::cos(i * M_PI / 180.0), r * std::sin(i * M_PI / 180.0));
  EXPECT_NEAR(arc_length(circle), 2.0 * M_PI * r, 0.01 * 2.0 * M_PI * r);

  const std::vector<Eigen::Vector2d> samples = sample_by_arc_length(circle, 1.0);
  double walked = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) walked += (samples[i] - samples[i - 1]).norm();
  EXPECT_NEAR(walked, arc_length(circle), 1e-3 * arc_length(circle));
}
