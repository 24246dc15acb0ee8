#include "core/pipeline/project_program.hpp"

namespace suiboku {

ProgramOptions program_options(const Project& project, const PlanChoices& choices) {
  ProgramOptions o;
  o.artist_order = choices.artist_order;
  o.keep_direction = choices.keep_direction;
  o.ink = project.painting.ink;
  return o;
}

}  // namespace suiboku
