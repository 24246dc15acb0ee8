#include "core/ink/brush_stroke.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/strokes/thickness.hpp"

using namespace suiboku;

namespace {

Stroke straight_stroke(InkStyle ink, bool picked = true) {
  Stroke s;
  s.id = 9;
  for (int i = 0; i <= 100; ++i) s.shape.points.emplace_back(10.0f + i, 20.0f);
  s.picked = picked;
  s.style.ink = ink;
  s.thickness = {4.0f, 20.0f};
  return s;
}

}  // namespace

TEST(BrushStroke, ResamplesEvenlyAndKeepsTheEnds) {
  const Polyline2D zig{{{0, 0}, {10, 0}, {10, 10}}, false};
  const auto p = resample_and_smooth(zig, 1.0f, 0.0f);
  ASSERT_GE(p.size(), 20u);
  EXPECT_TRUE(p.front().isApprox(Eigen::Vector2f(0, 0)));
  EXPECT_TRUE(p.back().isApprox(Eigen::Vector2f(10, 10)));
  for (std::size_t i = 1; i + 1 < p.size(); ++i) EXPECT_NEAR((p[i] - p[i - 1]).norm(), 1.0f, 1e-3f);
  // Smoothing rounds the corner but leaves the end points where they were.
  const auto s = resample_and_smooth(zig, 1.0f, 2.0f);
  EXPECT_TRUE(s.front().isApprox(Eigen::Vector2f(0, 0)));
  EXPECT_TRUE(s.back().isApprox(Eigen::Vector2f(10, 10)));
  float nearest_corner = 1e9f;
  for (const auto& q : s)
    nearest_corner = std::min(nearest_corner, (q - Eigen::Vector2f(10, 0)).norm());
  EXPECT_GT(nearest_corner, 0.5f);
}

TEST(BrushStroke, PlacesTheStrokeOnThePaperWithEquation3Widths) {
  ImageToPaper to_paper;
  to_paper.scale_mm_per_px = 0.5f;
  to_paper.offset_mm = {5.0f, 7.0f};
  const Stroke s = straight_stroke(InkStyle::NoutanThick);
  const BrushStroke b = make_brush_stroke(s, to_paper);
  EXPECT_EQ(b.id, 9u);
  ASSERT_GT(b.centre_mm.size(), 50u);
  EXPECT_EQ(b.width_mm.size(), b.centre_mm.size());
  EXPECT_EQ(b.tone.size(), b.centre_mm.size());
  EXPECT_TRUE(b.dryness.empty());  // Noutan
  EXPECT_TRUE(b.centre_mm.front().isApprox(to_paper.map({10, 20})));
  EXPECT_TRUE(b.centre_mm.back().isApprox(to_paper.map({110, 20})));
  const std::vector<float> t =
      stroke_thickness(static_cast<int>(b.width_mm.size()), s.thickness);  // pixels
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(b.width_mm[i], 0.5f * t[i], 1e-4f);
  const BrushStroke k = make_brush_stroke(straight_stroke(InkStyle::Kasure), to_paper);
  ASSERT_EQ(k.dryness.size(), k.centre_mm.size());
  EXPECT_GT(k.dryness.back(), k.dryness.front());  // Kasure runs drier along the stroke
}

TEST(BrushStroke, OnlyPickedStrokesArePaintedInOrder) {
  StrokeSet set;
  set.strokes = {straight_stroke(InkStyle::NoutanThick), straight_stroke(InkStyle::Kasure, false),
                 straight_stroke(InkStyle::NoutanLight)};
  set.strokes[0].id = 1;
  set.strokes[1].id = 2;
  set.strokes[2].id = 3;
  const auto b = brush_strokes(set, ImageToPaper{});
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].id, 1u);
  EXPECT_EQ(b[1].id, 3u);
  EXPECT_EQ(b[1].style.ink, InkStyle::NoutanLight);
}
