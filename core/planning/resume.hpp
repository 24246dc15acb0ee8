// Continuing an interrupted drawing (a pulled cable, an alarm, a killed process, a pause): the
// rest of a RobotProgram after its first `done` motions have been executed, so that no drawing
// move is lost or made twice.
//
//   1. lift straight up from where the arm is to the safe plane;
//   2. load the brush again with the ink actions that govern the next stroke (its own load, or
//      the last one before it: the brush may have dried while the arm waited);
//   3. if the interruption fell inside a CP run, travel above the last point drawn, lower onto
//      it and draw the run's remaining points; otherwise start again at the beginning of the
//      piece (travel, lower, …) it fell in — a load that was cut short is redone, not resumed.
//
// origin[i] is the original motion the resumed motion i is (−1 for 1–3's added motions), so a
// resumed drawing can itself be resumed. Durations are recomputed with the trapezoid
// (core/robot/trapezoid.hpp); every motion is checked again (core/planning/robot_program.hpp
// check_motion).
#pragma once

#include <vector>

#include "core/planning/robot_program.hpp"

namespace suiboku {

struct ResumedProgram {
  RobotProgram program;
  std::vector<long> origin;
};

ResumedProgram resume_program(const RobotProgram& program, std::size_t done,
                              const Eigen::Vector3d& arm_at, const Calibration& calibration);

// Recomputes every motion's duration from its predecessor (a CP run timed as one trapezoid on
// its last motion, as the planner does) and the summary's total time.
void retime(RobotProgram& program, const Calibration& calibration);

// For each motion, whether it is the last of its stroke (a stroke's motions are contiguous and
// share its id): the points where a drawing has finished a stroke.
std::vector<bool> stroke_ends(const RobotProgram& program);

}  // namespace suiboku
