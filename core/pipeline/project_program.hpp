// From a Project to the robot: the ProgramOptions both faces plan with (the CLI's `plan` / `draw`
// flags, the GUI's robot panel) — the artist's choices of order and direction, and the project's
// own ink model (core/planning/robot_program.hpp), so a painting is planned with the ink it was
// previewed with.
#pragma once

#include "core/pipeline/project.hpp"
#include "core/planning/robot_program.hpp"

namespace suiboku {

struct PlanChoices {
  bool artist_order = false;  // as edited; otherwise travel-minimising
  bool keep_direction = false;
  bool lead_for_lag = true;  // lead the handle for the calibrated brush lag (ProgramOptions)
};

ProgramOptions program_options(const Project& project, const PlanChoices& choices = {});

}  // namespace suiboku
