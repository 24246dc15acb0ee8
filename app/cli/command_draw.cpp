// suiboku-cli draw PROJECT --port PATH [--calibration FILE] [--order travel|artist]
//   [--keep-direction] [--in-flight N]
// Plans the project's program (as `plan` does, refused whole if unsafe) and draws it on a Dobot
// Magician — a real one on its serial port, or dobot-sim's pseudo-terminal — with a progress line
// and ETA on stderr.
#include <cmath>
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/plan_options.hpp"
#include "dobot/client.hpp"

namespace suiboku::cli {

int run_draw(int argc, char** argv) {
  std::vector<Flag> flags = plan_flags();
  flags.insert(flags.end(), {{"--port", true}, {"--in-flight", true}});
  const Arguments args(argc, argv, 2, flags);
  if (args.positional().size() != 1) throw UsageError("draw needs exactly one PROJECT file");
  const std::string port = args.required("--port");
  dobot::ClientOptions client_options;
  client_options.max_in_flight =
      static_cast<int>(args.number("--in-flight", 1, 32).value_or(client_options.max_in_flight));
  const PlanInputs in = plan_inputs_from_arguments(args);
  const Calibration& calibration = in.calibration;
  // Planned and checked in full before the port is even opened: no byte for an unsafe program.
  const RobotProgram program = plan_program(in.project.project.strokes, calibration, in.options);
  const auto link = dobot::open_link(port);
  dobot::DobotClient client(*link, client_options);
  client.connect(calibration);
  int last_percent = -1;
  client.draw(program, calibration, [&](const dobot::DrawProgress& p) {
    const int percent = static_cast<int>(100 * p.motion / std::max<std::size_t>(p.motions, 1));
    if (percent == last_percent) return;
    last_percent = percent;
    std::cerr << "\rdrawing " << percent << " % (stroke " << p.stroke << "), about "
              << static_cast<int>(std::ceil(p.estimated_left_s)) << " s left   " << std::flush;
  });
  std::cerr << '\n';
  std::cout << "drew " << program.summary.strokes << " strokes (" << program.motions.size()
            << " motions) on " << port << "; estimated " << program.summary.time_s << " s\n";
  return 0;
}

}  // namespace suiboku::cli
