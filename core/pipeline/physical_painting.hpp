// A project's painting as the calibrated arm will paint it: planned against the
// calibration (core/pipeline/project_program.hpp), its moves run through the calibrated brush's
// lag (core/planning/physical_preview.hpp) and rendered on the calibrated sheet
// (core/planning/robot_paper.hpp) — beside the digital preview of the same program on that sheet,
// which is what the arm would paint with a brush that did not bend.
//
//   digital   the picked strokes where the program puts them on the sheet
//   physical  the contact's strokes; with the handle led (PlanChoices::lead_for_lag) they keep
//             the digital shape, without it they show the corners the lag cuts
// Throws Error as plan_program does (nothing picked, an unsafe target).
#pragma once

#include <vector>

#include "core/ink/ink_painting.hpp"
#include "core/pipeline/project_program.hpp"

namespace suiboku {

struct PhysicalPainting {
  RobotProgram program;
  std::vector<BrushStroke> digital, physical;
  PaintingOptions options;  // the calibrated sheet, the project's seed
};

// The project's brush strokes on the calibrated sheet, where `program` put them, each width made
// the one the arm paints for it (the calibration's WidthLaw::painted_width): the digital preview
// on the sheet shows no width the arm cannot paint.
std::vector<BrushStroke> digital_on_sheet(const Project& project, const RobotProgram& program,
                                          const Calibration& calibration);

PhysicalPainting physical_painting(const Project& project, const Calibration& calibration,
                                   const PlanChoices& choices = {},
                                   float dpi = PaintingOptions{}.dpi);

}  // namespace suiboku
