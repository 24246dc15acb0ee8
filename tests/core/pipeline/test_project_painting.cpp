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
