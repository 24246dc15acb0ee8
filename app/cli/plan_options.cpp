#include "app/cli/plan_options.hpp"

#include <iostream>

#include "app/cli/cli_options.hpp"
#include "core/io/data_files.hpp"
#include "core/pipeline/project_program.hpp"

namespace suiboku::cli {

PlanInputs plan_inputs_from_arguments(const Arguments& args) {
  PlanInputs in;
  PlanChoices& choices = in.choices;
  if (const auto order = args.choice(kOrderOption)) choices.artist_order = *order == "artist";
  choices.keep_direction = args.has(kKeepDirectionOption);
  choices.lead_for_lag = !args.has(kNoLeadOption);
  in.calibration =
      load_calibration(args.value(kCalibrationOption).value_or(default_calibration_path()));
  in.project = load_project(args.positional()[0]);
  for (const std::string& w : in.project.warnings)
    std::cerr << "suiboku-cli: warning: " << w << '\n';
  in.options = program_options(in.project.project, choices);
  return in;
}

}  // namespace suiboku::cli
