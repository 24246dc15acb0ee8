// The calibrated sheet as a painting's paper: the rectangle the arm paints on
// (core/robot/calibration.hpp, robot millimetres) seen the way the painting is edited — image x
// runs along robot y, image y along robot x (the axis swap of core/planning/robot_program.hpp) — so
// the simulated arm's paper (dobot/sim_painter.hpp) and the digital preview of a program render on
// the same pixels.
//
//   paper (u, v) mm = (y − y_min, x − x_min)
#pragma once

#include "core/ink/paper.hpp"
#include "core/planning/robot_program.hpp"
#include "core/robot/calibration.hpp"

namespace suiboku {

PaperLayout robot_paper_layout(const Calibration& c);
Eigen::Vector2f robot_to_paper_mm(const Eigen::Vector2d& robot_xy, const Calibration& c);
// Where a program's image → robot map puts the image on that paper.
ImageToPaper image_to_robot_paper(const ImageToRobot& map, const Calibration& c);

}  // namespace suiboku
