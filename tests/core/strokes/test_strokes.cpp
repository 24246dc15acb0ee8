#include "core/strokes/strokes.hpp"

#include <gtest/gtest.h>

using namespace suiboku;

TEST(Strokes, NamesRoundTripAndUnknownNamesAreRefused) {
  for (const Region r : {Region::Outside, Region::Inside})
    EXPECT_EQ(parse_region(region_name(r)), r);
  for (const InkStyle s :
       {InkStyle::NoutanGradient, InkStyle::NoutanThick, InkStyle::NoutanLight, InkStyle::Kasure})
    EXPECT_EQ(parse_ink_style(ink_style_name(s)), s);
  for (const StrokeOrigin o : {StrokeOrigin::Vectorized, StrokeOrigin::Drawn})
    EXPECT_EQ(parse_stroke_origin(stroke_origin_name(o)), o);
  EXPECT_EQ(region_name(Region::Outside), "outside");
  EXPECT_EQ(ink_style_name(InkStyle::Kasure), "kasure");
  EXPECT_EQ(parse_default_pick("all"), DefaultPick::All);
  EXPECT_EQ(parse_default_pick("none"), DefaultPick::None);
  EXPECT_FALSE(parse_region("Outside"));
  EXPECT_FALSE(parse_ink_style("sumi"));
  EXPECT_FALSE(parse_default_pick(""));
}

TEST(Strokes, MakeStrokesPicksByRegionWithFreshIds) {
  const std::vector<Polyline2D> lines{
      {{{0, 0}, {1, 0}}, false}, {{{0, 1}, {1, 1}}, false}, {{{0, 2}, {1, 2}}, true}};
  const std::vector<Region> regions{Region::Outside, Region::Inside, Region::Outside};
  const Thickness t{3.0f, 9.0f};
  const StrokeStyle st{InkStyle::NoutanLight, 2.0f / 12, 1.0f};
  const StrokeSet s = make_strokes(lines, regions, DefaultPick::Outside, t, st);
  ASSERT_EQ(s.strokes.size(), 3u);
  EXPECT_EQ(s.num_picked(), 2u);
  EXPECT_TRUE(s.strokes[0].picked);
  EXPECT_FALSE(s.strokes[1].picked);
  EXPECT_EQ(s.next_id, s.strokes.back().id + 1);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(s.strokes[i].shape, lines[i]);
    EXPECT_EQ(s.strokes[i].region, regions[i]);
    EXPECT_EQ(s.strokes[i].origin, StrokeOrigin::Vectorized);
    EXPECT_EQ(s.strokes[i].thickness, t);
    EXPECT_EQ(s.strokes[i].style, st);
    EXPECT_EQ(s.find(s.strokes[i].id), &s.strokes[i]);
    EXPECT_EQ(s.index_of(s.strokes[i].id), i);
  }
  EXPECT_EQ(s.find(s.next_id), nullptr);
  EXPECT_FALSE(s.index_of(s.next_id));
  EXPECT_EQ(make_strokes(lines, regions, DefaultPick::All).num_picked(), 3u);
  EXPECT_EQ(make_strokes(lines, regions, DefaultPick::None).num_picked(), 0u);
}
