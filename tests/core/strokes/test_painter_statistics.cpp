#include "core/strokes/painter_statistics.hpp"

#include <gtest/gtest.h>

using namespace suiboku;

namespace {

Stroke straight(float x0, float y, float length_px, Region region, bool picked) {
  Stroke s;
  for (int i = 0; i <= static_cast<int>(length_px); ++i)
    s.shape.points.emplace_back(x0 + static_cast<float>(i), y);
  s.region = region;
  s.picked = picked;
  return s;
}

}  // namespace

TEST(PainterStatistics, CountsLengthsOnThePaperAndShortStrokes) {
  StrokeSet set;
  const float mm_per_px = 0.5f;
  // Picked: 100, 40, 10, 4 mm (200, 80, 20, 8 px); one unpicked stroke is left out.
  set.strokes = {
      straight(0, 0, 200, Region::Outside, true), straight(0, 50, 80, Region::Inside, true),
      straight(0, 100, 20, Region::Inside, true), straight(100, 100, 8, Region::Inside, true),
      straight(0, 150, 300, Region::Inside, false)};
  const PainterStatistics st = painter_statistics(set, mm_per_px);
  EXPECT_EQ(st.picked, 4u);
  EXPECT_EQ(st.outside, 1u);
  EXPECT_EQ(st.inside, 3u);
  EXPECT_FLOAT_EQ(st.total_mm, 154.0f);
  EXPECT_FLOAT_EQ(st.median_mm, 25.0f);    // (40 + 10) / 2
  EXPECT_FLOAT_EQ(st.short_share, 0.25f);  // 4 mm only: 10 mm is not shorter than 10 mm
  EXPECT_EQ(st.side_by_side_pairs, 0u);
}

TEST(PainterStatistics, FindsADoubledLine) {
  StrokeSet set;
  set.strokes = {straight(0, 0, 200, Region::Outside, true),
                 straight(20, 2, 150, Region::Inside, true),    // 1 mm beside the first
                 straight(20, 2, 150, Region::Inside, false)};  // unpicked: not counted
  EXPECT_EQ(painter_statistics(set, 0.5f).side_by_side_pairs, 1u);
  set.strokes[1].picked = false;
  const PainterStatistics st = painter_statistics(set, 0.5f);
  EXPECT_EQ(st.side_by_side_pairs, 0u);
  EXPECT_EQ(st.picked, 1u);
  EXPECT_FLOAT_EQ(st.median_mm, 100.0f);
  EXPECT_EQ(painter_statistics(StrokeSet{}, 0.5f).picked, 0u);
}
