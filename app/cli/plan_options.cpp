#include "app/cli/plan_options.hpp"

#include <iostream>

#include "core/io/data_files.hpp"
#include "core/pipeline/project_program.hpp"

namespace suiboku::cli {

std::vector<Flag> plan_flags() {
  return {{"--calibration", true},
          {"--order", true},
          {"--keep-direction", false},
          {"--no-lead", false}};
}

PlanInputs plan_inputs_from_arguments(const Arguments& args) {
  PlanInputs in;
  PlanChoices& choices = in.choices;
  if (const auto order = args.value("--order")) {
    if (*order != "travel" && *order != "artist")
      throw UsageError("--order: '" + *order + "' is not one of travel, artist");
    choices.artist_order = *order == "artist";
  }
  choices.keep_direction = args.has("--keep-direction");
  choices.lead_for_lag = !args.has("--no-lead");
  in.calibration =
      load_calibration(args.value("--calibration").value_or(default_calibration_path()));
  in.project = load_project(args.positional()[0]);
  for (const std::string& w : in.project.warnings)
    std::cerr << "suiboku-cli: warning: " << w << '\n';
  in.options = program_options(in.project.project, choices);
  return in;
}

}  // namespace suiboku::cli
