#include "core/strokes/stroke_bounds.hpp"

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/ink/paper.hpp"

using namespace suiboku;

namespace {

StrokeSet line(std::initializer_list<Eigen::Vector2f> points, bool picked = true) {
  StrokeSet set;
  Stroke s;
  s.id = 7;
  s.picked = picked;
  s.shape.points = points;
  set.strokes.push_back(s);
  set.next_id = 8;
  return set;
}

std::string bounds_error(const StrokeSet& set) {
  try {
    check_stroke_bounds(set, 200, 100, "p.suiboku");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(StrokeBounds, PointsInTheImageOrItsMarginPass) {
  EXPECT_EQ(bounds_error(line({{0, 0}, {200, 100}})), "");
  EXPECT_EQ(bounds_error(line({{-19, -19}, {219, 119}})), "");  // margin: 10 % of 200 px
}

TEST(StrokeBounds, AStrokeOutsideIsNamedByFileIndexAndId) {
  const std::string msg = bounds_error(line({{10, 10}, {221, 50}}));
  EXPECT_EQ(msg.rfind("p.suiboku: strokes.items[0] (stroke 7): point 1 (221, 50) lies outside", 0),
            0u)
      << msg;
  EXPECT_NE(bounds_error(line({{3e38f, 0}, {0, 0}})).find("outside"), std::string::npos);
  EXPECT_NE(bounds_error(line({{2147483648.0f, 0}, {0, 0}})).find("outside"), std::string::npos);
}

TEST(StrokeBounds, OnePointAndOversizedStrokesAreRefused) {
  EXPECT_NE(bounds_error(line({{10, 10}})).find("(stroke 7): a stroke needs at least 2 points"),
            std::string::npos);
  StrokeSet big = line({});
  big.strokes[0].shape.points.assign(kMaxStrokePoints + 1, Eigen::Vector2f(5, 5));
  EXPECT_NE(bounds_error(big).find("more than 100000 points"), std::string::npos);
}

TEST(PaintingFrame, IsTheImageUnlessAPickedStrokeReachesIntoTheMargin) {
  const PaintingFrame image = painting_frame(line({{90, 40}, {98, 40}}), 200, 100);
  EXPECT_EQ(image.centre_px, Eigen::Vector2d(100, 50));
  EXPECT_EQ(image.half_extent_px, Eigen::Vector2d(100, 50));
  const PaintingFrame wide = painting_frame(line({{-10, 40}, {98, 40}}), 200, 100);
  EXPECT_EQ(wide.half_extent_px, Eigen::Vector2d(110, 50));
  // An unpicked stroke does not count.
  EXPECT_EQ(painting_frame(line({{-10, 40}, {98, 40}}, false), 200, 100).half_extent_px,
            Eigen::Vector2d(100, 50));
}

TEST(PaintingFrame, AnEightPixelLineKeepsTheImagesScaleOnThePaper) {
  // The preview's paper map: an 8 px line is drawn at the image's own scale, not blown up.
  const PaperLayout paper;  // 200 mm square, 10 mm margin
  const ImageToPaper fitted =
      fit_frame_to_paper(painting_frame(line({{96, 50}, {104, 50}}), 200, 100), paper);
  EXPECT_FLOAT_EQ(fitted.scale_mm_per_px, fit_image_to_paper(200, 100, paper).scale_mm_per_px);
  EXPECT_FLOAT_EQ(fitted.scale_mm_per_px, 180.0f / 200.0f);
}
