#include "core/pipeline/project_painting.hpp"

#include <gtest/gtest.h>

using namespace suiboku;

TEST(ProjectPainting, ThePickedStrokesOnTheProjectsPaper) {
  Project p;
  p.camera.width = 400;
  p.camera.height = 200;
  p.painting.paper = {300.0f, 300.0f, 20.0f};
  p.painting.seed = 77;
  // A stroke across the middle of the image, and one that is not picked.
  Polyline2D middle, other;
  for (int x = 100; x <= 300; x += 5) middle.points.emplace_back(static_cast<float>(x), 100.0f);
  other.points = {{10, 10}, {60, 10}};
  p.strokes =
      make_strokes({middle, other}, {Region::Outside, Region::Inside}, DefaultPick::Outside);
  const std::vector<BrushStroke> b = painting_strokes(p);
  ASSERT_EQ(b.size(), 1u);
  // The image (400 × 200 px) fits the 260 mm inside the margins: 0.65 mm a pixel, centred, so
  // the image centre (200, 100) is the paper's centre (150, 150). By hand, not by the map.
  const Eigen::Vector2f mid = b[0].centre_mm[b[0].centre_mm.size() / 2];
  EXPECT_NEAR(mid.x(), 150.0f, 0.5f);
  EXPECT_NEAR(mid.y(), 150.0f, 0.05f);
  EXPECT_NEAR(b[0].centre_mm.back().x() - b[0].centre_mm.front().x(), 200 * 0.65f, 0.5f);

  const PaintingOptions o = painting_options(p, 300.0f);
  EXPECT_EQ(o.paper, p.painting.paper);
  EXPECT_EQ(o.seed, 77u);
  EXPECT_EQ(o.dpi, 300.0f);
  EXPECT_EQ(painting_options(p).dpi, PaintingOptions{}.dpi);
}

TEST(ProjectPainting, TheStatisticsMeasureThePickedStrokesOnThePaintingsPaper) {
  Project p;
  p.camera.width = 400;
  p.camera.height = 200;
  p.painting.paper = {300.0f, 300.0f, 20.0f};  // 0.65 mm a pixel, as above
  Polyline2D middle, lower, other;
  for (int x = 100; x <= 300; x += 5) middle.points.emplace_back(static_cast<float>(x), 100.0f);
  for (int x = 100; x <= 110; x += 5) lower.points.emplace_back(static_cast<float>(x), 180.0f);
  other.points = {{10, 10}, {60, 10}};
  p.strokes = make_strokes({middle, lower, other},
                           {Region::Outside, Region::Inside, Region::Inside}, DefaultPick::All);
  p.strokes.strokes[2].picked = false;
  const PainterStatistics st = painting_statistics(p);
  EXPECT_EQ(st.picked, 2u);
  EXPECT_EQ(st.outside, 1u);
  EXPECT_EQ(st.inside, 1u);
  // By hand: 200 px and 10 px at 0.65 mm a pixel.
  EXPECT_NEAR(st.total_mm, 210 * 0.65f, 0.01f);
  EXPECT_NEAR(st.short_share, 0.5f, 1e-6f);  // the 6.5 mm stroke is under 10 mm
  EXPECT_EQ(painting_map(p).scale_mm_per_px,
            fit_image_to_paper(400, 200, p.painting.paper).scale_mm_per_px);
}
