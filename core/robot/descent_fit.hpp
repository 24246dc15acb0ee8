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

// The brush's width law: the one mapping between a descent and the width it paints, which the
// planner (width → descent) and every preview (descent → width) use.
//   table  the measured monotone table (descents and widths both increasing): piecewise linear
//          through it and never beyond it — a width narrower than its narrowest is painted at its
//          first descent, as narrow as the brush was seen to go; one wider than its widest at
//          its last, the brush saturated there;
//   line   without a table, the fitted line h − h_tip = w·t + b (paper §VI.B), between the
//          widths it gives at the touch (descent 0) and at max_descent_mm.
// painted_width() is what the arm really paints for a wanted width; a wanted width outside
// [narrowest_mm(), widest_mm()] is not what the arm will paint, and the planner says so.
struct WidthLaw {
  DescentFit line;
  std::vector<DescentSample> table;  // empty: the line
  double max_descent_mm = 18.0;

  double descent_for(double width_mm) const;  // in [0, max_descent_mm]
  double width_at(double descent_mm) const;   // clamped to the law's range
  double painted_width(double width_mm) const { return width_at(descent_for(width_mm)); }
  double narrowest_mm() const;
  double widest_mm() const;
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
