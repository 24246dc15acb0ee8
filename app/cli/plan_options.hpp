// What `plan`, `draw` and `preview --physical` share: the planning flags (--calibration FILE,
// --order travel|artist, --keep-direction, --no-lead: the handle not led for the calibrated
// brush lag) and loading the calibration and the project they plan from.
#pragma once

#include <vector>

#include "app/cli/arguments.hpp"
#include "core/pipeline/project.hpp"
#include "core/pipeline/project_program.hpp"
#include "core/planning/robot_program.hpp"
#include "core/robot/calibration.hpp"

namespace suiboku::cli {

struct PlanInputs {
  Calibration calibration;
  LoadedProject project;
  PlanChoices choices;     // the flags, as given
  ProgramOptions options;  // program_options(project, choices)
};

// The project is the one positional argument; its warnings go to stderr.
PlanInputs plan_inputs_from_arguments(const Arguments& args);

}  // namespace suiboku::cli
