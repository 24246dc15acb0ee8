// Stroke optimization (paper §VI.A, Eq. 2): a cubic B-spline (core/planning/bspline.hpp) fitted to
// a stroke's points X_k by minimising
//   f = ½ Σ_k e_SD,k + α ∫‖C′‖² dt + β ∫‖C″‖² dt
// where e_SD is the squared-distance-minimisation error of Wang, Pottmann & Liu 2006 — at the foot
// point C(t_k) with unit tangent T, unit normal N towards the centre of curvature, radius ρ and
// signed distance d of X_k along N:
//   e_SD = d/(d − ρ) ((C − X)·T)² + ((C − X)·N)²    if d < 0
//   e_SD = ((C − X)·N)²                              if 0 ≤ d < ρ
// (plus a small point-distance share so nothing slides freely on straight stretches). Each
// iteration updates the foot points (Newton projection), freezes the frames, and runs NLopt's
// LD_LBFGS with the analytic gradient on the control points, damped towards the iteration's start
// (the frozen model is only valid near it); ≈ 15 iterations (paper Fig. 10).
// α and β are scaled by K/L² and K/L⁴ (K points, L the stroke's length), so they do not depend
// on the stroke's size or sampling.
//
// The initial curve is the plain B-spline whose control points are taken evenly (by chord
// length) along the stroke's own points — it cuts every bend — and the iterations pull it onto
// the points (paper Fig. 10 b–d). The number of control points grows with length and turning:
// 4 + L/control_spacing_px + turning/turn_per_point (turning measured every control_spacing_px).
//
//   out: samples C_i every sample_step (arc length), thickness t_i by Eq. 3
#pragma once

#include <vector>

#include "core/base/polyline2d.hpp"
#include "core/planning/bspline.hpp"
#include "core/strokes/strokes.hpp"

namespace suiboku {

struct StrokeFitOptions {
  double alpha = 0.01;
  double beta = 20.0;
  int iterations = 15;
  int lbfgs_evaluations = 60;  // per iteration (warm-started from the last)
  double control_spacing_px = 32.0;
  double turn_per_point_rad = 0.3;
  int max_control_points = 200;
  double sample_step_px = 2.0;
  double damping = 0.5;      // trust region per iteration, in units of K / m (points per control)
  double point_share = 0.1;  // weight of the plain point distance added to e_SD
};

struct StrokeFit {
  BSpline2 initial;  // the plain B-spline on the stroke's points (the same control-point count)
  BSpline2 spline;   // after SDM
  std::vector<Eigen::Vector2d> samples;
  std::vector<float> thickness;
  std::vector<double> energy;  // f after each iteration
};

int control_point_count(const std::vector<Eigen::Vector2d>& points, const StrokeFitOptions& o);

// m control points taken evenly by chord length along the points.
BSpline2 control_polygon_bspline(const std::vector<Eigen::Vector2d>& points, int m);

StrokeFit fit_stroke(const Polyline2D& shape, const Thickness& thickness,
                     const StrokeFitOptions& options = {});

// Distances from the points to the curve (densely sampled): the largest and the mean.
struct CurveDistance {
  double hausdorff = 0.0, mean = 0.0;
};
CurveDistance curve_distance(const BSpline2& curve, const std::vector<Eigen::Vector2d>& points);

// The curve's arc length, from the dense table sample_by_arc_length walks (32 evaluations per
// control point): what sampling it will cover, known before any sample is made.
double arc_length(const BSpline2& curve);

// Samples every `step` along the curve's arc length (end point included).
std::vector<Eigen::Vector2d> sample_by_arc_length(const BSpline2& curve, double step);

// Angle of contingence (Bribiesca): the turning angle of a polyline at each interior vertex,
// radians, signed.
std::vector<double> contingence_angles(const std::vector<Eigen::Vector2d>& polyline);

}  // namespace suiboku
