#include "core/robot/image_to_robot.hpp"

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/ink/paper.hpp"

using namespace suiboku;

namespace {

StrokeSet picked_line(Eigen::Vector2f a, Eigen::Vector2f b) {
  StrokeSet set;
  Stroke s;
  s.id = 1;
  s.picked = true;
  s.shape.points = {a, b};
  set.strokes.push_back(s);
  set.next_id = 2;
  return set;
}

ProgramOptions with_image(int w, int h) {
  ProgramOptions o;
  o.image_width_px = w;
  o.image_height_px = h;
  return o;
}

}  // namespace

TEST(ImageToRobot, TheScaleNeverGrowsPastTheImagesOwnFit) {
  const Calibration c;
  const double room_x = 0.5 * (c.paper.x_max - c.paper.x_min) - c.margin_mm;
  const double room_y = 0.5 * (c.paper.y_max - c.paper.y_min) - c.margin_mm;
  const double image_fit = std::min(room_x / 128.0, room_y / 128.0);  // a 256 px square image
  // An 8 px line alone: the image's scale, not one that stretches the line across the sheet.
  const ImageToRobot line = fit_frame_to_robot(
      program_frame(picked_line({124, 128}, {132, 128}), with_image(256, 256)), c);
  EXPECT_DOUBLE_EQ(line.s, image_fit);
  EXPECT_EQ(line.centroid_px, Eigen::Vector2d(128, 128));
  // The image's centre goes to the sheet's centre.
  EXPECT_NEAR(line.map({128, 128}).x(), 0.5 * (c.paper.x_min + c.paper.x_max), 1e-9);
}

TEST(ImageToRobot, PlanAndPreviewShrinkAlikeForAStrokeInTheMargin) {
  const Calibration c;
  const PaperLayout paper;
  const StrokeSet inside = picked_line({20, 20}, {200, 200});
  const StrokeSet margin = picked_line({-20, -20}, {200, 200});  // 20 px into the margin
  const auto robot = [&](const StrokeSet& s) {
    return fit_frame_to_robot(program_frame(s, with_image(256, 256)), c).s;
  };
  const auto preview = [&](const StrokeSet& s) {
    return static_cast<double>(
        fit_frame_to_paper(painting_frame(s, 256, 256), paper).scale_mm_per_px);
  };
  EXPECT_LT(robot(margin), robot(inside));
  EXPECT_NEAR(robot(margin) / robot(inside), preview(margin) / preview(inside), 1e-6);
  EXPECT_NEAR(robot(margin) / robot(inside), 128.0 / 148.0, 1e-6);
}

TEST(ImageToRobot, WithoutAnImageTheStrokesFrameIsUsedAndAPointIsRefused) {
  const ProgramOptions none;
  const PaintingFrame f = program_frame(picked_line({10, 20}, {30, 20}), none);
  EXPECT_EQ(f.centre_px, Eigen::Vector2d(20, 20));
  EXPECT_DOUBLE_EQ(f.half_extent_px.x(), 10.0);
  EXPECT_GT(f.half_extent_px.y(), 0.0);
  EXPECT_THROW(program_frame(picked_line({10, 20}, {10, 20}), none), Error);
  StrokeSet unpicked = picked_line({10, 20}, {30, 20});
  unpicked.strokes[0].picked = false;
  EXPECT_THROW(program_frame(unpicked, none), Error);
}
