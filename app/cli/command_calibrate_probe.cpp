// suiboku-cli calibrate probe --port PATH -o CALIBRATION.json [--calibration FILE] [--script FILE]
// The probing, line by line from stdin (or --script): the user jogs the arm and says what
// the tip is on. Commands:
//   jog x|y|z|r MM       a fixed step (r: degrees)
//   down [MM], up [MM]   the tip 0.5 mm (or MM) lower / higher
//   hold x|y|z|r +|- S   a continuous jog for S seconds (a held key)
//   goto X Y Z           straight there                  home    the arm's homing
//   pose                 prints where the tip is
//   corner | tip | light | thick   the tip is on a paper corner / just touches the paper / is on
//                        the light or thick stone's ink surface over its centre
//   done                 fits (core/calibration/probe_fit.hpp) and writes the calibration
// Implausible probes (not on a plane, a tilt over 5°, a stone out of reach) are refused naming the
// probe; nothing is written then.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command_outputs.hpp"
#include "app/cli/commands.hpp"
#include "core/base/error.hpp"
#include "core/calibration/probe_fit.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/data_files.hpp"
#include "dobot/client.hpp"
#include "dobot/probe_session.hpp"
#include "dobot/transport.hpp"

namespace suiboku::cli {
namespace {

// One command; false at "done".
bool run_command(dobot::ProbeSession& s, const std::string& line, std::ostream& out) {
  std::istringstream in(line);
  std::string cmd;
  if (!(in >> cmd) || cmd[0] == '#') return true;
  const auto number = [&](const char* what) {
    double v = 0.0;
    if (!(in >> v) || !std::isfinite(v)) throw Error("'" + line + "': " + what + " expected");
    return v;
  };
  if (cmd == "done") return false;
  if (cmd == "jog") {
    std::string a;
    in >> a;
    s.step(dobot::probe_axis(a), number("a distance"));
  } else if (cmd == "down" || cmd == "up") {
    // The default step, or a finer one given to close in on the touch.
    const double mm = (in >> std::ws).eof() ? dobot::kTipStepMm : number("a step in mm");
    if (!(mm > 0.0 && mm <= 10.0)) throw Error("'" + line + "': a step in (0, 10] mm");
    s.step(2, cmd == "down" ? -mm : mm);
  } else if (cmd == "hold") {
    std::string a, sign;
    in >> a >> sign;
    if (sign != "+" && sign != "-") throw Error("'" + line + "': + or - expected");
    s.hold(dobot::probe_axis(a), sign == "+", std::clamp(number("seconds"), 0.0, 30.0));
  } else if (cmd == "goto") {
    const double x = number("X"), y = number("Y"), z = number("Z");
    s.go({x, y, z});
  } else if (cmd == "home") {
    s.home();
  } else if (cmd == "pose" || cmd == "corner" || cmd == "tip" || cmd == "light" || cmd == "thick") {
    const Eigen::Vector3d p = cmd == "pose"     ? s.at()
                              : cmd == "corner" ? s.record(dobot::ProbeKind::Corner)
                              : cmd == "tip"    ? s.record(dobot::ProbeKind::Tip)
                              : cmd == "light"  ? s.record(dobot::ProbeKind::Light)
                                                : s.record(dobot::ProbeKind::Thick);
    out << std::fixed << std::setprecision(2) << cmd << " at (" << p.x() << ", " << p.y() << ", "
        << p.z() << ")\n";
  } else {
    throw Error("'" + line +
                "': unknown command (jog, down, hold, goto, home, pose, corner, tip, "
                "light, thick, done)");
  }
  return true;
}

}  // namespace

int run_calibrate_probe(const Arguments& args) {
  if (!args.positional().empty()) throw UsageError("calibrate probe takes no file");
  const std::string port = args.required(kPortOption), out = args.required(kOutputOption);
  CommandOutputs outputs(args, {"-o"}, {"--calibration", "--script"});
  const Calibration base =
      load_calibration(args.value(kCalibrationOption).value_or(default_calibration_path()));
  std::ifstream script;
  if (const auto f = args.value(kScriptOption)) {
    script.open(*f);
    if (!script) throw file_error(*f, "cannot be opened for reading");
  }
  std::istream& in = args.has(kScriptOption) ? static_cast<std::istream&>(script) : std::cin;
  const auto link = dobot::open_link(port);
  dobot::DobotClient client(*link);
  client.connect(base);
  dobot::ProbeSession s(client, base);
  std::cout << "probe: jog the tip onto 3 or 4 paper corners ('corner' at each), step it down onto "
               "the paper ('down' … 'tip'), onto each ink stone's surface ('light', 'thick'); "
               "'done' to fit\n";
  std::string line;
  bool finished = false;
  while (std::getline(in, line))
    if (!run_command(s, line, std::cout)) {
      finished = true;
      break;
    }
  if (!finished) throw Error("the probing ended without 'done': nothing written");
  const Calibration c = s.calibration();
  const dobot::ProbeReport report = s.report();
  if (report.plane)
    std::cout << std::fixed << std::setprecision(3) << "paper plane from " << report.corners
              << " corners: largest residual " << report.plane->max_residual_mm << " mm, tilt "
              << report.plane->tilt_deg << " deg\n";
  std::cout << std::fixed << std::setprecision(3)
            << "tip touches the paper at z = " << report.tip_at_centre_z_mm
            << " mm at its centre\n";
  write_file_atomically(out, calibration_to_json(c));
  outputs.commit();
  std::cout << "wrote " << out << "\n";
  return 0;
}

}  // namespace suiboku::cli
