#include "core/robot/descent_fit.hpp"

#include <gtest/gtest.h>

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
