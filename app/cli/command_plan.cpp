// suiboku-cli plan PROJECT [--calibration FILE] [--order travel|artist] [--keep-direction]
//   -o PROGRAM.json
// Plans the robot program for the project's picked strokes (core/robot_program.hpp) against a
// calibration (default: resources/calibration.json) and prints its summary. An unsafe program is
// refused whole, nothing written.
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/plan_options.hpp"
#include "core/atomic_file.hpp"

namespace suiboku::cli {

int run_plan(int argc, char** argv) {
  std::vector<Flag> flags = plan_flags();
  flags.push_back({"-o", true});
  const Arguments args(argc, argv, 2, flags);
  if (args.positional().size() != 1) throw UsageError("plan needs exactly one PROJECT file");
  const std::string out = args.required("-o");
  const PlanInputs in = plan_inputs_from_arguments(args);
  const Calibration& calibration = in.calibration;
  const ProgramOptions& options = in.options;
  const LoadedProject& loaded = in.project;
  const RobotProgram program = plan_program(loaded.project.strokes, calibration, options);
  write_file_atomically(out, program_to_json(program));
  // The naive plan for comparison: the artist's order, the brush loaded before every stroke.
  ProgramOptions naive_options = options;
  naive_options.artist_order = true;
  naive_options.dip_every_stroke = true;
  const ProgramSummary naive =
      plan_program(loaded.project.strokes, calibration, naive_options).summary;
  const ProgramSummary& s = program.summary;
  std::cout << "wrote " << out << ": " << s.strokes << " strokes, " << s.dips << " dips, drawn "
            << s.drawn_mm << " mm, travel " << s.travel_mm << " mm (pen-up: artist order "
            << s.travel_artist_mm << " mm, travel order " << s.travel_ordered_mm
            << " mm), estimated " << s.time_s << " s, " << program.motions.size() << " motions\n"
            << "naive plan (artist order, a dip before every stroke): " << naive.dips << " dips, "
            << "estimated " << naive.time_s << " s; this plan takes " << s.time_s / naive.time_s
            << " of it\n";
  return 0;
}

}  // namespace suiboku::cli
