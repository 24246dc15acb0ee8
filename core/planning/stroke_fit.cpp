#include "core/planning/stroke_fit.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

#include "core/base/error.hpp"
#include "core/strokes/thickness.hpp"

namespace suiboku {
namespace {

std::vector<double> chord_parameters(const std::vector<Eigen::Vector2d>& p) {
  std::vector<double> t(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) t[i] = t[i - 1] + (p[i] - p[i - 1]).norm();
  const double total = t.back();
  for (double& v : t) v = total > 0.0 ? v / total : 0.0;
  return t;
}

double polyline_length(const std::vector<Eigen::Vector2d>& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

// A fixed quadratic model of e_SD for one point, valid for one iteration.
struct PointTerm {
  BasisAt basis;
  Eigen::Vector2d x, tangent, normal;
  double wt = 0.0, wn = 1.0;  // weights of the tangential and normal squared components
};

struct Problem {
  int m = 0;
  std::vector<PointTerm> terms;
  Eigen::MatrixXd smooth;        // α' G1 + β' G2
  std::vector<double> previous;  // control points at the start of the iteration
  double damping = 0.0;          // weight of ‖P − P_previous‖² (a trust region)
};

double energy(const Problem& pr, const double* x, double* grad) {
  const int m = pr.m;
  if (grad) std::fill(grad, grad + 2 * m, 0.0);
  double f = 0.0;
  for (const PointTerm& t : pr.terms) {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int j = 0; j < 4; ++j) {
      const int i = t.basis.first + j;
      c += t.basis.n[static_cast<std::size_t>(j)] * Eigen::Vector2d(x[2 * i], x[2 * i + 1]);
    }
    const Eigen::Vector2d r = c - t.x;
    const double rt = r.dot(t.tangent), rn = r.dot(t.normal);
    f += 0.5 * (t.wt * rt * rt + t.wn * rn * rn);
    if (grad) {
      const Eigen::Vector2d g = t.wt * rt * t.tangent + t.wn * rn * t.normal;
      for (int j = 0; j < 4; ++j) {
        const int i = t.basis.first + j;
        grad[2 * i] += t.basis.n[static_cast<std::size_t>(j)] * g.x();
        grad[2 * i + 1] += t.basis.n[static_cast<std::size_t>(j)] * g.y();
      }
    }
  }
  // Smoothness: Σ_ij S_ij P_i·P_j, gradient 2 S P (S is banded: cubic bases overlap over 4).
  for (int i = 0; i < m; ++i)
    for (int j = std::max(0, i - 3); j <= std::min(m - 1, i + 3); ++j) {
      const double s = pr.smooth(i, j);
      if (s == 0.0) continue;
      f += s * (x[2 * i] * x[2 * j] + x[2 * i + 1] * x[2 * j + 1]);
      if (grad) {
        grad[2 * i] += 2.0 * s * x[2 * j];
        grad[2 * i + 1] += 2.0 * s * x[2 * j + 1];
      }
    }
  // Damping towards the iteration's start: the frozen SDM model is only valid near it.
  if (pr.damping > 0.0)
    for (int i = 0; i < 2 * m; ++i) {
      const double d = x[i] - pr.previous[static_cast<std::size_t>(i)];
      f += pr.damping * d * d;
      if (grad) grad[i] += 2.0 * pr.damping * d;
    }
  return f;
}

double nlopt_energy(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  return energy(*static_cast<const Problem*>(data), x, grad);
}

// Foot point of x on the curve near parameter t: a few Newton steps on ‖C(t) − x‖².
double project(const BSpline2& c, const Eigen::Vector2d& x, double t) {
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector2d p, d1, d2;
    c.eval(t, p, d1, d2);
    const Eigen::Vector2d r = p - x;
    const double g = r.dot(d1), h = d1.squaredNorm() + r.dot(d2);
    if (h <= 1e-12) break;
    t = std::clamp(t - g / h, 0.0, 1.0);
  }
  return t;
}

}  // namespace

int control_point_count(const std::vector<Eigen::Vector2d>& p, const StrokeFitOptions& o) {
  // Turning measured on the polyline taken every control_spacing_px: pixel noise is not turning.
  std::vector<Eigen::Vector2d> coarse{p.front()};
  for (const auto& q : p)
    if ((q - coarse.back()).norm() >= o.control_spacing_px) coarse.push_back(q);
  if ((coarse.back() - p.back()).norm() > 0.0) coarse.push_back(p.back());
  double turning = 0.0;
  for (const double a : contingence_angles(coarse)) turning += std::abs(a);
  const double n = 4.0 + polyline_length(p) / o.control_spacing_px + turning / o.turn_per_point_rad;
  return std::clamp(static_cast<int>(std::lround(n)), 4,
                    std::max(4, std::min(o.max_control_points, static_cast<int>(p.size()))));
}

BSpline2 control_polygon_bspline(const std::vector<Eigen::Vector2d>& p, int m) {
  if (p.size() < 2) throw Error("a B-spline needs at least two points");
  const std::vector<double> t = chord_parameters(p);
  BSpline2 s;
  for (int j = 0; j < m; ++j) {
    const double tj = static_cast<double>(j) / (m - 1);
    const std::size_t i =
        static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), tj) - t.begin());
    if (i == 0) {
      s.control.push_back(p.front());
    } else if (i >= p.size()) {
      s.control.push_back(p.back());
    } else {
      const double u = t[i] > t[i - 1] ? (tj - t[i - 1]) / (t[i] - t[i - 1]) : 0.0;
      s.control.push_back(p[i - 1] + u * (p[i] - p[i - 1]));
    }
  }
  return s;
}

namespace {

// The frozen SDM model at a foot point t of the curve (the squared-distance minimisation's
// tangent and normal weights), for the data point x.
PointTerm sdm_term(const BSpline2& spline, const Eigen::Vector2d& x, double t, int m,
                   const StrokeFitOptions& o) {
  Eigen::Vector2d foot, d1, d2;
  spline.eval(t, foot, d1, d2);
  const double speed = d1.norm();
  PointTerm term;
  term.basis = cubic_basis(m, t);
  term.x = x;
  if (speed < 1e-12) {
    term.tangent = {1.0, 0.0};
    term.normal = {0.0, 1.0};
    term.wt = term.wn = 1.0;
  } else {
    term.tangent = d1 / speed;
    const double kappa = (d1.x() * d2.y() - d1.y() * d2.x()) / (speed * speed * speed);
    // Normal towards the centre of curvature; ρ > 0.
    term.normal =
        Eigen::Vector2d(-term.tangent.y(), term.tangent.x()) * (kappa >= 0.0 ? 1.0 : -1.0);
    const double rho = std::abs(kappa) > 1e-12 ? 1.0 / std::abs(kappa) : 1e12;
    const double d = (x - foot).dot(term.normal);
    term.wt = d < 0.0 ? d / (d - rho) : 0.0;
    term.wn = 1.0;
  }
  term.wt += o.point_share;
  term.wn += o.point_share;
  return term;
}

// Foot points: the nearest of a dense sampling within three knot spans of the last foot point
// `t[i]`, then Newton (Newton alone can jump to the wrong lobe of a tight wiggle); and the
// frozen SDM model at each.
std::vector<PointTerm> foot_point_terms(const BSpline2& spline,
                                        const std::vector<Eigen::Vector2d>& x,
                                        std::vector<double>& t, int m, const StrokeFitOptions& o) {
  const int per_span = 16, dense = (m - 3) * per_span;
  std::vector<Eigen::Vector2d> table(static_cast<std::size_t>(dense) + 1);
  for (int q = 0; q <= dense; ++q)
    table[static_cast<std::size_t>(q)] = spline.at(static_cast<double>(q) / dense);
  std::vector<PointTerm> terms;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int centre = static_cast<int>(std::lround(t[i] * dense));
    int best = centre;
    double best_d = std::numeric_limits<double>::infinity();
    for (int q = std::max(0, centre - 3 * per_span); q <= std::min(dense, centre + 3 * per_span);
         ++q) {
      const double d = (table[static_cast<std::size_t>(q)] - x[i]).squaredNorm();
      if (d < best_d) best_d = d, best = q;
    }
    t[i] = project(spline, x[i], static_cast<double>(best) / dense);
    terms.push_back(sdm_term(spline, x[i], t[i], m, o));
  }
  return terms;
}

// One quasi-Newton solve of the iteration's model from `v`. LBFGS reports a generic failure when
// its line search can make no progress (typically at the optimum of this iteration's model); the
// point it returns is then still the best it found. Keep it only if it is finite and no worse
// than where this iteration started. Returns the energy at the kept point.
double minimise(nlopt::opt& opt, const Problem& pr, std::vector<double>& v) {
  const std::vector<double> start = v;
  const double f_start = energy(pr, start.data(), nullptr);
  double f = f_start;
  try {
    opt.optimize(v, f);
  } catch (const nlopt::roundoff_limited&) {
  } catch (const nlopt::forced_stop&) {
  } catch (const std::runtime_error&) {  // NLOPT_FAILURE
  }
  f = energy(pr, v.data(), nullptr);
  if (!std::isfinite(f) || f > f_start) {
    v = start;
    f = f_start;
  }
  return f;
}

}  // namespace

StrokeFit fit_stroke(const Polyline2D& shape, const Thickness& thickness,
                     const StrokeFitOptions& o) {
  std::vector<Eigen::Vector2d> x;
  for (const auto& p : shape.points) x.push_back(p.cast<double>());
  if (shape.closed && x.size() > 2) x.push_back(x.front());
  if (x.size() < 2) throw Error("stroke optimization needs at least two points");
  const int m = control_point_count(x, o);
  StrokeFit fit;
  fit.initial = control_polygon_bspline(x, m);
  fit.spline = fit.initial;

  const double length = std::max(polyline_length(x), 1e-6);
  const double k = static_cast<double>(x.size());
  Problem pr;
  pr.m = m;
  Eigen::MatrixXd g1, g2;
  smoothness_gram(m, g1, g2);
  pr.smooth = o.alpha * k / (length * length) * g1 + o.beta * k / std::pow(length, 4) * g2;
  std::vector<double> t = chord_parameters(x);

  nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(2 * m));
  opt.set_min_objective(nlopt_energy, &pr);
  opt.set_maxeval(o.lbfgs_evaluations);
  opt.set_ftol_rel(1e-10);
  opt.set_xtol_rel(1e-9);
  std::vector<double> v(static_cast<std::size_t>(2 * m));
  for (int it = 0; it < o.iterations; ++it) {
    pr.terms = foot_point_terms(fit.spline, x, t, m, o);
    for (int j = 0; j < m; ++j) {
      v[static_cast<std::size_t>(2 * j)] = fit.spline.control[static_cast<std::size_t>(j)].x();
      v[static_cast<std::size_t>(2 * j + 1)] = fit.spline.control[static_cast<std::size_t>(j)].y();
    }
    pr.previous = v;
    pr.damping = o.damping * k / m;
    const double f = minimise(opt, pr, v);
    for (int j = 0; j < m; ++j)
      fit.spline.control[static_cast<std::size_t>(j)] = {v[static_cast<std::size_t>(2 * j)],
                                                         v[static_cast<std::size_t>(2 * j + 1)]};
    fit.energy.push_back(f);
  }
  fit.samples = sample_by_arc_length(fit.spline, o.sample_step_px);
  fit.thickness = stroke_thickness(static_cast<int>(fit.samples.size()), thickness);
  return fit;
}

namespace {

// (t, s) at a dense set of parameters: s the arc length from t = 0.
struct ArcLengthTable {
  std::vector<double> ts, ss;
};

ArcLengthTable arc_length_table(const BSpline2& c) {
  const int dense = std::max(64, 32 * static_cast<int>(c.control.size()));
  ArcLengthTable table{std::vector<double>(static_cast<std::size_t>(dense) + 1), {}};
  table.ss.assign(table.ts.size(), 0.0);
  Eigen::Vector2d prev = c.at(0.0);
  for (std::size_t i = 0; i < table.ts.size(); ++i) {
    table.ts[i] = static_cast<double>(i) / dense;
    const Eigen::Vector2d p = c.at(table.ts[i]);
    if (i > 0) table.ss[i] = table.ss[i - 1] + (p - prev).norm();
    prev = p;
  }
  return table;
}

}  // namespace

double arc_length(const BSpline2& c) {
  return arc_length_table(c).ss.back();
}

std::vector<Eigen::Vector2d> sample_by_arc_length(const BSpline2& c, double step) {
  const ArcLengthTable table = arc_length_table(c);  // dense (t, s), then inverted
  const std::vector<double>& ts = table.ts;
  const std::vector<double>& ss = table.ss;
  const double total = ss.back();
  std::vector<Eigen::Vector2d> out;
  const int n = std::max(1, static_cast<int>(std::ceil(total / step)));
  for (int k = 0; k <= n; ++k) {
    const double s = std::min(total, k * total / n);
    const std::size_t j =
        std::min(static_cast<std::size_t>(std::lower_bound(ss.begin(), ss.end(), s) - ss.begin()),
                 ts.size() - 1);
    double t = ts[j];
    if (j > 0 && ss[j] > ss[j - 1]) {
      const double u = (s - ss[j - 1]) / (ss[j] - ss[j - 1]);
      t = ts[j - 1] + u * (ts[j] - ts[j - 1]);
    }
    out.push_back(c.at(t));
  }
  return out;
}

CurveDistance curve_distance(const BSpline2& c, const std::vector<Eigen::Vector2d>& points) {
  const std::vector<Eigen::Vector2d> dense = sample_by_arc_length(c, 0.05);
  CurveDistance d;
  for (const auto& p : points) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < dense.size(); ++i) {
      const Eigen::Vector2d ab = dense[i] - dense[i - 1];
      const double l2 = ab.squaredNorm();
      const double u = l2 > 0 ? std::clamp((p - dense[i - 1]).dot(ab) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, (dense[i - 1] + u * ab - p).norm());
    }
    d.hausdorff = std::max(d.hausdorff, best);
    d.mean += best;
  }
  if (!points.empty()) d.mean /= static_cast<double>(points.size());
  return d;
}

std::vector<double> contingence_angles(const std::vector<Eigen::Vector2d>& p) {
  std::vector<double> a;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Eigen::Vector2d u = p[i] - p[i - 1], v = p[i + 1] - p[i];
    if (u.norm() == 0.0 || v.norm() == 0.0) {
      a.push_back(0.0);
      continue;
    }
    a.push_back(std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v)));
  }
  return a;
}

}  // namespace suiboku
