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

// The planner's width → descent: piecewise-linear through a monotone table (descents and widths
// both increasing) when there is one, the fitted line otherwise. Below the table's narrowest
// width the descent goes on down along the line's slope from the first entry (the planner clamps
// it at 0, the tip touching); above its widest it stays at the last entry (a saturated brush).
struct DescentCurve {
  DescentFit line;
  std::vector<DescentSample> table;  // empty: the line
  double descent_for(double width_mm) const;
};

// Piecewise-linear interpolation of the descent for `width_mm` through `table` (≥ 1 entry, both
// columns increasing), clamped to the first and the last entry.
double interpolate_descent(const std::vector<DescentSample>& table, double width_mm);

// A monotone (non-decreasing) table made strictly increasing: each run of equal widths (one pool
// of the isotonic regression) becomes one entry at the run's mean descent.
std::vector<DescentSample> collapse_plateaus(const std::vector<DescentSample>& monotone);

// The paper's Table I.
std::vector<DescentSample> paper_descent_table();

// Throws Error with fewer than two samples or when every width is the same.
DescentFit fit_descent(const std::vector<DescentSample>& samples);

}  // namespace suiboku
