#include "core/pipeline/physical_painting.hpp"

#include "core/planning/physical_preview.hpp"
#include "core/planning/robot_paper.hpp"

namespace suiboku {

PhysicalPainting physical_painting(const Project& project, const Calibration& calibration,
                                   const PlanChoices& choices, float dpi) {
  PhysicalPainting p;
  p.program = plan_program(project.strokes, calibration, program_options(project, choices));
  p.digital = brush_strokes(project.strokes, image_to_robot_paper(p.program.image_map, calibration),
                            {}, project.painting.ink);
  p.physical =
      physical_strokes(contact_runs(p.program.motions, calibration), calibration, p.digital);
  p.options.paper = robot_paper_layout(calibration);
  p.options.dpi = dpi;
  p.options.seed = project.painting.seed;
  return p;
}

}  // namespace suiboku
