#include "core/robot/descent_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>

#include "core/base/error.hpp"
#include "core/base/piecewise_linear.hpp"

namespace suiboku {
namespace {

double width_of(const DescentSample& s) {
  return s.width_mm;
}
double descent_of(const DescentSample& s) {
  return s.descent_mm;
}

}  // namespace

std::vector<DescentSample> paper_descent_table() {
  const double widths[9] = {3, 4, 5, 6.5, 10.5, 12, 13, 14, 14.5};
  std::vector<DescentSample> t;
  for (int i = 0; i < 9; ++i) t.push_back({2.0 + 2.0 * i, widths[i]});
  return t;
}

double interpolate_descent(const std::vector<DescentSample>& t, double width_mm) {
  if (t.empty()) throw Error("the descent table is empty");
  return interpolate_held(t, width_mm, width_of, descent_of);
}

double WidthLaw::descent_for(double width_mm) const {
  const double d =
      table.empty() ? line.descent_for(width_mm) : interpolate_descent(table, width_mm);
  return std::clamp(d, 0.0, max_descent_mm);
}

double WidthLaw::width_at(double descent_mm) const {
  const double d = std::clamp(descent_mm, 0.0, max_descent_mm);
  if (table.empty()) return line.w > 0.0 ? std::max(0.0, (d - line.b) / line.w) : 0.0;
  return interpolate_held(table, d, descent_of, width_of);
}

double WidthLaw::narrowest_mm() const {
  return table.empty() ? width_at(0.0) : table.front().width_mm;
}

double WidthLaw::widest_mm() const {
  return table.empty() ? width_at(max_descent_mm) : table.back().width_mm;
}

std::vector<DescentSample> collapse_plateaus(const std::vector<DescentSample>& m) {
  std::vector<DescentSample> out;
  std::size_t i = 0;
  while (i < m.size()) {
    std::size_t j = i;
    double sum = 0.0;
    for (; j < m.size() && m[j].width_mm == m[i].width_mm; ++j) sum += m[j].descent_mm;
    out.push_back({sum / static_cast<double>(j - i), m[i].width_mm});
    i = j;
  }
  return out;
}

DescentFit fit_descent(const std::vector<DescentSample>& s) {
  if (s.size() < 2) throw Error("the descent fit needs at least two (descent, width) pairs");
  const Eigen::Index n = static_cast<Eigen::Index>(s.size());
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd h(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a(i, 0) = s[static_cast<std::size_t>(i)].width_mm;
    a(i, 1) = 1.0;
    h(i) = s[static_cast<std::size_t>(i)].descent_mm;
  }
  if ((a.col(0).array() - a.col(0).mean()).abs().maxCoeff() == 0.0)
    throw Error("the descent fit needs at least two different widths");
  const Eigen::Vector2d x = a.colPivHouseholderQr().solve(h);
  const Eigen::VectorXd r = h - a * x;
  const double ss_tot = (h.array() - h.mean()).square().sum();
  DescentFit f;
  f.w = x(0);
  f.b = x(1);
  f.r2 = ss_tot > 0.0 ? 1.0 - r.squaredNorm() / ss_tot : 1.0;
  return f;
}

}  // namespace suiboku
