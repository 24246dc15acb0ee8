#include "core/base/option_range.hpp"

#include <gtest/gtest.h>

#include "core/ink/paper.hpp"
#include "core/strokes/strokes.hpp"
#include "core/vectorize/polyline_joining.hpp"
#include "core/vectorize/vectorize.hpp"

using namespace suiboku;

TEST(OptionRange, PositionsAreWholeStepsAndRoundTrip) {
  const OptionRange twelfths{1.0f / 12.0f, 7.0f / 12.0f, 4.0f / 12.0f, 12.0f};
  EXPECT_EQ(twelfths.min_position(), 1);
  EXPECT_EQ(twelfths.max_position(), 7);
  for (int p = 1; p <= 7; ++p) {
    EXPECT_EQ(twelfths.position(twelfths.value(p)), p);
    EXPECT_FLOAT_EQ(twelfths.value(p), static_cast<float>(p) / 12.0f);
  }
  EXPECT_EQ(twelfths.position(0.3f), 4);  // the nearest step
  EXPECT_TRUE(twelfths.contains(0.5f));
  EXPECT_FALSE(twelfths.contains(0.6f));
  EXPECT_FALSE(twelfths.contains(0.0f));
}

TEST(OptionRange, TheOptionStructsStartAtTheirPublishedDefaults) {
  // The paper's defaults (§V, Table I): μ 160, t_min 4 and t_max 25 px, λ 4/12, T_dip 1.5 s.
  EXPECT_EQ(VectorizeOptions{}.mu, 160.0f);
  EXPECT_EQ(kMuOption.range.default_value, VectorizeOptions{}.mu);
  EXPECT_EQ(Thickness{}.t_min, 4.0f);
  EXPECT_EQ(Thickness{}.t_max, 25.0f);
  EXPECT_EQ(kTMinOption.range.default_value, Thickness{}.t_min);
  EXPECT_EQ(kTMaxOption.range.default_value, Thickness{}.t_max);
  EXPECT_FLOAT_EQ(StrokeStyle{}.dipped_ratio, 4.0f / 12.0f);
  EXPECT_EQ(StrokeStyle{}.dip_time_s, 1.5f);
  // Every default lies in its range, and λ's and T_dip's ranges are the paper's.
  // The sheet (200 mm square, 10 mm margin) and the joints (12 px, 35°) start there too.
  EXPECT_EQ(PaperLayout{}, (PaperLayout{200.0f, 200.0f, 10.0f}));
  EXPECT_EQ(JoinOptions{}.max_gap_px, 12.0f);
  EXPECT_EQ(JoinOptions{}.max_turn_deg, 35.0f);
  for (const OptionRange& r :
       {kMuOption.range, kTMinOption.range, kTMaxOption.range, kDippedRatioOption.range,
        kDipTimeOption.range, kPaperWidthOption.range, kPaperMarginOption.range,
        JoinOptions::kGapOption.range, JoinOptions::kOutlineTurnOption.range})
    EXPECT_TRUE(r.contains(r.default_value));
  EXPECT_FLOAT_EQ(kDippedRatioOption.range.min, 1.0f / 12.0f);
  EXPECT_FLOAT_EQ(kDippedRatioOption.range.max, 7.0f / 12.0f);
  EXPECT_EQ(kDipTimeOption.range.min, 0.5f);
  EXPECT_EQ(kDipTimeOption.range.max, 3.0f);
  EXPECT_EQ(kDipTimeOption.range.position(1.5f), 15);  // tenths of a second
}
