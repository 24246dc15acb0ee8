#include "core/pipeline/physical_painting.hpp"

#include "core/planning/physical_preview.hpp"
#include "core/planning/robot_paper.hpp"

namespace suiboku {

std::vector<BrushStroke> digital_on_sheet(const Project& project, const RobotProgram& program,
                                          const Calibration& calibration) {
  std::vector<BrushStroke> strokes =
      brush_strokes(project.strokes, image_to_robot_paper(program.image_map, calibration), {},
                    project.painting.ink);
  const WidthLaw law = width_law(calibration);
  for (BrushStroke& s : strokes)
    for (float& w : s.width_mm) w = static_cast<float>(law.painted_width(w));
  return strokes;
}

PhysicalPainting physical_painting(const Project& project, const Calibration& calibration,
                                   const PlanChoices& choices, float dpi) {
  PhysicalPainting p;
  p.program = plan_program(project.strokes, calibration, program_options(project, choices));
  p.digital = digital_on_sheet(project, p.program, calibration);
  p.physical =
      physical_strokes(contact_runs(p.program.motions, calibration), calibration, p.digital);
  p.options.paper = robot_paper_layout(calibration);
  p.options.dpi = dpi;
  p.options.seed = project.painting.seed;
  return p;
}

}  // namespace suiboku
