// The brush's width ↔ descent relation (paper §VI.B, Table I): a least-squares line
// h − h_tip = w·t + b through measured (descent, width) pairs, with its coefficient of
// determination R². The paper's nine pairs (descent 2 … 18 mm → width 3 … 14.5 mm) give
// w = 1.178, b = −0.801, R² = 0.957.
#pragma once

#include <vector>

namespace suiboku {

struct DescentSample {
  double descent_mm = 0.0;  // h − h_tip
  double width_mm = 0.0;    // t, measured at the widest part of the stroke
};

struct DescentFit {
  double w = 0.0, b = 0.0, r2 = 0.0;
  double descent_for(double width_mm) const { return w * width_mm + b; }
};

// The paper's Table I.
std::vector<DescentSample> paper_descent_table();

// Throws Error with fewer than two samples or when every width is the same.
DescentFit fit_descent(const std::vector<DescentSample>& samples);

}  // namespace suiboku
