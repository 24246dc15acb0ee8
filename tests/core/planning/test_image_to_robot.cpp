#include "core/planning/image_to_robot.hpp"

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

std::vector<Eigen::Vector2d> samples(const StrokeSet& set) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : set.strokes[0].shape.points) out.push_back(p.cast<double>());
  return out;
}

}  // namespace

TEST(ImageToRobot, TheScaleNeverGrowsPastTheImagesOwnFit) {
  const Calibration c;
  const double room_x = 0.5 * (c.paper.x_max - c.paper.x_min) - c.margin_mm;
  const double room_y = 0.5 * (c.paper.y_max - c.paper.y_min) - c.margin_mm;
  const double image_fit = std::min(room_x / 128.0, room_y / 128.0);  // a 256 px square image
  // An 8 px line alone: the image's scale, where the strokes' own fit would stretch it.
  const std::vector<Eigen::Vector2d> line = {{124, 128}, {132, 128}};
  const ImageToRobot m = fit_frame_to_robot(program_frame(line, 256, 256), c);
  EXPECT_DOUBLE_EQ(m.s, image_fit);
  EXPECT_GT(fit_image_to_robot(line, c).s, 10 * image_fit);
  EXPECT_EQ(m.centroid_px, Eigen::Vector2d(128, 128));
  EXPECT_NEAR(m.map({128, 128}).x(), 0.5 * (c.paper.x_min + c.paper.x_max), 1e-9);
}

TEST(ImageToRobot, PlanAndPreviewShrinkAlikeForAStrokeInTheMargin) {
  const Calibration c;
  const PaperLayout paper;
  const StrokeSet inside = picked_line({20, 20}, {200, 200});
  const StrokeSet margin = picked_line({-20, -20}, {200, 200});  // 20 px into the margin
  const auto robot = [&](const StrokeSet& s) {
    return fit_frame_to_robot(program_frame(samples(s), 256, 256), c).s;
  };
  const auto preview = [&](const StrokeSet& s) {
    return static_cast<double>(
        fit_frame_to_paper(painting_frame(s, 256, 256), paper).scale_mm_per_px);
  };
  EXPECT_LT(robot(margin), robot(inside));
  EXPECT_NEAR(robot(margin) / robot(inside), preview(margin) / preview(inside), 1e-6);
  EXPECT_NEAR(robot(margin) / robot(inside), 128.0 / 148.0, 1e-6);
}

TEST(ImageToRobot, NothingPickedIsAnError) {
  EXPECT_THROW(program_frame({}, 256, 256), Error);
}

TEST(ImageToRobot, PlanningWithTheImageKeepsAnEightPixelLineSmall) {
  StrokeSet set = picked_line({124, 128}, {132, 128});
  ProgramOptions o;
  o.image_width_px = o.image_height_px = 256;
  const Calibration c;
  const RobotProgram p = plan_program(set, c, o);
  const double image_fit = fit_frame_to_robot(program_frame(samples(set), 256, 256), c).s;
  EXPECT_NEAR(p.summary.scale_mm_per_px, image_fit, 1e-9);
  EXPECT_LT(p.summary.drawn_mm, 8.5 * image_fit);
  EXPECT_LE(p.summary.dips, 2);
}
