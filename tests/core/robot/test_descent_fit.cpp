#include "core/robot/descent_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/base/error.hpp"

using namespace suiboku;

TEST(DescentFit, ThePapersTableGivesThePapersLine) {
  const std::vector<DescentSample> t = paper_descent_table();
  ASSERT_EQ(t.size(), 9u);
  EXPECT_EQ(t.front().descent_mm, 2.0);
  EXPECT_EQ(t.back().descent_mm, 18.0);
  EXPECT_EQ(t.front().width_mm, 3.0);
  EXPECT_EQ(t.back().width_mm, 14.5);
  const DescentFit f = fit_descent(t);
  // Published in the paper (§VI.B): w = 1.178, b = −0.801, R² = 0.957.
  EXPECT_NEAR(f.w, 1.178, 5e-4);
  EXPECT_NEAR(f.b, -0.801, 5e-4);
  EXPECT_NEAR(f.r2, 0.957, 5e-4);
  EXPECT_DOUBLE_EQ(f.descent_for(10.0), f.w * 10.0 + f.b);
}

TEST(DescentFit, AnExactLineIsRecoveredAndDegenerateTablesRefused) {
  std::vector<DescentSample> s;
  for (const double w : {2.0, 5.0, 9.0}) s.push_back({0.5 * w + 1.0, w});
  const DescentFit f = fit_descent(s);
  EXPECT_NEAR(f.w, 0.5, 1e-12);
  EXPECT_NEAR(f.b, 1.0, 1e-12);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  EXPECT_THROW(fit_descent({{1.0, 2.0}}), Error);
  EXPECT_THROW(fit_descent({{1.0, 2.0}, {3.0, 2.0}}), Error);  // every width the same
}

TEST(DescentFit, TheTableIsInterpolatedPiecewiseLinearlyAndClampedToItsEnds) {
  const std::vector<DescentSample> t{{2.0, 1.0}, {6.0, 5.0}, {14.0, 7.0}};
  EXPECT_DOUBLE_EQ(interpolate_descent(t, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(interpolate_descent(t, 5.0), 6.0);
  EXPECT_DOUBLE_EQ(interpolate_descent(t, 7.0), 14.0);
  EXPECT_DOUBLE_EQ(interpolate_descent(t, 3.0), 4.0);    // halfway between the first two
  EXPECT_DOUBLE_EQ(interpolate_descent(t, 6.5), 12.0);   // three quarters of the way to the last
  EXPECT_DOUBLE_EQ(interpolate_descent(t, 0.2), 2.0);    // clamped below
  EXPECT_DOUBLE_EQ(interpolate_descent(t, 30.0), 14.0);  // and above
  EXPECT_THROW(interpolate_descent({}, 1.0), Error);
}

TEST(WidthLaw, TheTableIsTheLawAndNeverExtrapolated) {
  const std::vector<DescentSample> t{{2.0, 1.0}, {6.0, 5.0}, {14.0, 7.0}};
  const DescentFit line{1.5, -1.0, 1.0};
  const WidthLaw law{line, t, 18.0};
  EXPECT_DOUBLE_EQ(law.descent_for(6.5), 12.0);
  // Thinner than the table's first width: its first descent, not the line's slope below it (the
  // brush was never seen thinner); wider than its last: saturated.
  EXPECT_DOUBLE_EQ(law.descent_for(0.4), 2.0);
  EXPECT_DOUBLE_EQ(law.descent_for(30.0), 14.0);
  EXPECT_DOUBLE_EQ(law.narrowest_mm(), 1.0);
  EXPECT_DOUBLE_EQ(law.widest_mm(), 7.0);
  // Descent → width is the same table read the other way, clamped to its ends.
  EXPECT_DOUBLE_EQ(law.width_at(4.0), 3.0);
  EXPECT_DOUBLE_EQ(law.width_at(10.0), 6.0);
  EXPECT_DOUBLE_EQ(law.width_at(0.0), 1.0);
  EXPECT_DOUBLE_EQ(law.width_at(17.0), 7.0);
  // So what the arm paints for a wanted width is the wanted width inside the law, its nearest end
  // outside it.
  for (double w = 0.0; w < 10.0; w += 0.25)
    EXPECT_NEAR(law.painted_width(w), std::clamp(w, 1.0, 7.0), 1e-12) << w;
}

TEST(WidthLaw, WithoutATableTheLineBetweenTheTouchAndTheDeepestDescent) {
  const DescentFit line{1.5, -1.0, 1.0};  // descent = 1.5 t − 1: the touch paints 2/3 mm
  const WidthLaw law{line, {}, 11.0};
  EXPECT_DOUBLE_EQ(law.descent_for(6.5), 1.5 * 6.5 - 1.0);
  EXPECT_DOUBLE_EQ(law.descent_for(0.2), 0.0);    // below the touch's width: the touch
  EXPECT_DOUBLE_EQ(law.descent_for(30.0), 11.0);  // never deeper than max_descent
  EXPECT_NEAR(law.narrowest_mm(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(law.widest_mm(), 8.0, 1e-12);
  for (double w = 0.0; w < 12.0; w += 0.25)
    EXPECT_NEAR(law.painted_width(w), std::clamp(w, 2.0 / 3.0, 8.0), 1e-12) << w;
}

TEST(DescentFit, PlateausOfAMonotoneTableBecomeOneEntryAtTheirMeanDescent) {
  const std::vector<DescentSample> m{{2, 1}, {4, 3}, {6, 3}, {8, 3}, {10, 4}, {12, 5}, {14, 5}};
  const std::vector<DescentSample> c = collapse_plateaus(m);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_DOUBLE_EQ(c[0].descent_mm, 2.0);
  EXPECT_DOUBLE_EQ(c[1].descent_mm, 6.0);
  EXPECT_DOUBLE_EQ(c[1].width_mm, 3.0);
  EXPECT_DOUBLE_EQ(c[2].descent_mm, 10.0);
  EXPECT_DOUBLE_EQ(c[3].descent_mm, 13.0);
  EXPECT_DOUBLE_EQ(c[3].width_mm, 5.0);
  EXPECT_TRUE(collapse_plateaus({}).empty());
}
