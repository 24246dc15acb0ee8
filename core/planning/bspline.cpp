#include "core/planning/bspline.hpp"

#include <algorithm>
#include <cmath>

namespace suiboku {
namespace {

double knot(int m, int i) {
  // Clamped uniform: i = 0 … m + 3.
  const int spans = m - 3;
  if (i <= 3) return 0.0;
  if (i >= m) return 1.0;
  return static_cast<double>(i - 3) / spans;
}

// The Piegl & Tiller table ndu of span `span` at t: the basis functions of every degree up to 3
// on and above the diagonal, the knot differences below it (A2.3's first half).
void basis_triangle(int m, int span, double t, double (&ndu)[4][4]) {
  constexpr int p = 3;
  double left[p + 1], right[p + 1];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - knot(m, span + 1 - j);
    right[j] = knot(m, span + j) - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double tmp = ndu[j][r] != 0.0 ? ndu[r][j - 1] / ndu[j][r] : 0.0;
      ndu[r][j] = saved + right[r + 1] * tmp;
      saved = left[j - r] * tmp;
    }
    ndu[j][j] = saved;
  }
}

}  // namespace

BasisAt cubic_basis(int m, double t) {
  constexpr int p = 3;
  t = std::clamp(t, 0.0, 1.0);
  const int spans = m - 3;
  const int span = std::min(3 + static_cast<int>(std::floor(t * spans)), m - 1);  // knot index
  // A2.3: basis functions and derivatives.
  double ndu[p + 1][p + 1];
  basis_triangle(m, span, t, ndu);
  double ders[3][p + 1] = {};
  for (int j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
  double a[2][p + 1];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= 2; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        a[s2][0] = ndu[pk + 1][rk] != 0.0 ? a[s1][0] / ndu[pk + 1][rk] : 0.0;
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = r - 1 <= pk ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] =
            ndu[pk + 1][rk + j] != 0.0 ? (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j] : 0.0;
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = ndu[pk + 1][r] != 0.0 ? -a[s1][k - 1] / ndu[pk + 1][r] : 0.0;
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      std::swap(s1, s2);
    }
  }
  for (int k = 1; k <= 2; ++k) {
    const double f = k == 1 ? p : p * (p - 1);
    for (int j = 0; j <= p; ++j) ders[k][j] *= f;
  }
  BasisAt b;
  b.first = span - p;
  for (int j = 0; j <= p; ++j) {
    b.n[static_cast<std::size_t>(j)] = ders[0][j];
    b.d1[static_cast<std::size_t>(j)] = ders[1][j];
    b.d2[static_cast<std::size_t>(j)] = ders[2][j];
  }
  return b;
}

Eigen::Vector2d BSpline2::at(double t) const {
  Eigen::Vector2d c, d1, d2;
  eval(t, c, d1, d2);
  return c;
}

Eigen::Vector2d BSpline2::d1(double t) const {
  Eigen::Vector2d c, d1, d2;
  eval(t, c, d1, d2);
  return d1;
}

Eigen::Vector2d BSpline2::d2(double t) const {
  Eigen::Vector2d c, d1, d2;
  eval(t, c, d1, d2);
  return d2;
}

void BSpline2::eval(double t, Eigen::Vector2d& c, Eigen::Vector2d& d1, Eigen::Vector2d& d2) const {
  const BasisAt b = cubic_basis(static_cast<int>(control.size()), t);
  c = d1 = d2 = Eigen::Vector2d::Zero();
  for (int j = 0; j < 4; ++j) {
    const Eigen::Vector2d& p = control[static_cast<std::size_t>(b.first + j)];
    c += b.n[static_cast<std::size_t>(j)] * p;
    d1 += b.d1[static_cast<std::size_t>(j)] * p;
    d2 += b.d2[static_cast<std::size_t>(j)] * p;
  }
}

void smoothness_gram(int m, Eigen::MatrixXd& g1, Eigen::MatrixXd& g2) {
  g1 = Eigen::MatrixXd::Zero(m, m);
  g2 = Eigen::MatrixXd::Zero(m, m);
  // 3-point Gauss–Legendre: exact for the quartic ‖C′‖² and the quadratic ‖C″‖² on a span.
  const double x[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  const int spans = m - 3;
  for (int s = 0; s < spans; ++s) {
    const double a = static_cast<double>(s) / spans, h = 1.0 / spans;
    for (int q = 0; q < 3; ++q) {
      const double t = a + 0.5 * h * (x[q] + 1.0), wq = 0.5 * h * w[q];
      const BasisAt b = cubic_basis(m, t);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          g1(b.first + i, b.first + j) +=
              wq * b.d1[static_cast<std::size_t>(i)] * b.d1[static_cast<std::size_t>(j)];
          g2(b.first + i, b.first + j) +=
              wq * b.d2[static_cast<std::size_t>(i)] * b.d2[static_cast<std::size_t>(j)];
        }
    }
  }
}

}  // namespace suiboku
