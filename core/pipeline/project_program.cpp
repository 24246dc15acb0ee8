#include "core/pipeline/project_program.hpp"

namespace suiboku {

ProgramOptions program_options(const Project& project, const PlanChoices& choices) {
  ProgramOptions o;
  o.artist_order = choices.artist_order;
  o.keep_direction = choices.keep_direction;
  o.compensate_lag = choices.lead_for_lag;
  o.ink = project.painting.ink;
  // The image the strokes live in: the plan maps it as the preview does (image_to_robot.hpp).
  o.image_width_px = project.camera.width;
  o.image_height_px = project.camera.height;
  return o;
}

}  // namespace suiboku
