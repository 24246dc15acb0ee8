#include "core/planning/robot_paper.hpp"

#include <gtest/gtest.h>

using namespace suiboku;

TEST(RobotPaper, TheSheetIsSeenWithTheAxesSwapped) {
  Calibration c;
  c.paper = {180.0, 280.0, -60.0, 60.0};
  c.margin_mm = 8.0;
  const PaperLayout p = robot_paper_layout(c);
  EXPECT_EQ(p.width_mm, 120.0f);   // along robot y
  EXPECT_EQ(p.height_mm, 100.0f);  // along robot x
  EXPECT_EQ(p.margin_mm, 8.0f);
  EXPECT_TRUE(robot_to_paper_mm({180.0, -60.0}, c).isApprox(Eigen::Vector2f(0, 0)));
  EXPECT_TRUE(robot_to_paper_mm({230.0, 10.0}, c).isApprox(Eigen::Vector2f(70, 50)));
}

TEST(RobotPaper, AnImagePointLandsWhereTheProgramPutsIt) {
  const Calibration c;
  const std::vector<Eigen::Vector2d> px{{100, 50}, {400, 300}, {250, 120}};
  const ImageToRobot map = fit_image_to_robot(px, c);
  const ImageToPaper to_paper = image_to_robot_paper(map, c);
  for (const Eigen::Vector2d& p : px) {
    // Two routes: image → robot → paper, and the composed image → paper map.
    const Eigen::Vector2f direct = to_paper.map(p.cast<float>());
    const Eigen::Vector2f via = robot_to_paper_mm(map.map(p), c);
    EXPECT_LT((direct - via).norm(), 1e-3f) << p.transpose();
  }
}
