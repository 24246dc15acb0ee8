#include "core/base/fixed_text.hpp"

#include <gtest/gtest.h>

using namespace suiboku;

TEST(FixedText, RoundsToTheGivenDecimals) {
  EXPECT_EQ(fixed_text(1.0), "1.00");
  EXPECT_EQ(fixed_text(-0.8014), "-0.80");
  EXPECT_EQ(fixed_text(2.675, 1), "2.7");
  EXPECT_EQ(fixed_text(12.0, 0), "12");
}
