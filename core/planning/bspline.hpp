// Clamped uniform cubic B-splines in the plane: m ≥ 4 control points, knots
// 0,0,0,0, 1/(m−3), …, (m−4)/(m−3), 1,1,1,1, parameter t ∈ [0, 1]; C(0) and C(1) are the first
// and last control points. Basis functions and their first two derivatives by the Cox–de Boor
// recursion (Piegl & Tiller, The NURBS Book, A2.2–A2.3).
//
//   control  m points (pixels or mm)
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace suiboku {

// The four non-zero basis functions at t (and d/dt, d²/dt²): control points first … first + 3.
struct BasisAt {
  int first = 0;
  std::array<double, 4> n{}, d1{}, d2{};
};
BasisAt cubic_basis(int m, double t);

struct BSpline2 {
  std::vector<Eigen::Vector2d> control;
  Eigen::Vector2d at(double t) const;
  Eigen::Vector2d d1(double t) const;
  Eigen::Vector2d d2(double t) const;
  // C, C′ and C″ at t from one basis evaluation.
  void eval(double t, Eigen::Vector2d& c, Eigen::Vector2d& d1, Eigen::Vector2d& d2) const;
};

// ∫₀¹ B_i^(k) B_j^(k) dt for k = 1 and 2 (m × m, dense): the smoothness terms ∫‖C′‖² = Σ P_i·P_j
// G1_ij and ∫‖C″‖² likewise, exact (Gauss–Legendre per knot span).
void smoothness_gram(int m, Eigen::MatrixXd& g1, Eigen::MatrixXd& g2);

}  // namespace suiboku
