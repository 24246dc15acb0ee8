// dobot-sim [--link PATH] [--calibration FILE] [--brush FILE] [--paper OUT.png] [--dpi D]
//   [--photo OUT.jpg] [--photo-tilt DEG] [--trace OUT.json]
//   [--time-scale X] [--queue N] [--queue-full no-ack|ack-drop] [--drop-rate P]
//   [--corrupt-rate P] [--corrupt-gap BYTES] [--reply-delay MIN_MS[:MAX_MS]] [--disconnect-after N]
//   [--alarm-after N] [--alarm-code C] [--seed S]
// The simulated Dobot Magician on a pseudo-terminal (dobot/sim_session.hpp): prints the port's
// path, answers the Dobot protocol like the device, runs its queue in simulated time, paints the
// calibrated paper with the brush, and on SIGINT / SIGTERM writes the paper and the trace.
// --brush: the arm's own truth (core/robot/brush_truth.hpp) — its brush's width curve, the tip's
// touch height, the true paper plane and ink stones — painted with instead of the calibration.
// --photo: the paper as a phone photographs it (core/ink/phone_photo.hpp), JPEG, on exit too;
// --photo-tilt DEG (default 12) tilts the camera from straight above.
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>

#include "core/base/error.hpp"
#include "core/robot/brush_truth.hpp"
#include "core/robot/calibration.hpp"
#include "dobot/sim_session.hpp"

namespace {

std::atomic<bool> stop{false};
void on_signal(int) {
  stop = true;
}

constexpr const char* kUsage =
    "usage: dobot-sim [--link PATH] [--calibration FILE] [--brush FILE] [--paper OUT.png]"
    " [--dpi D] [--photo OUT.jpg] [--photo-tilt DEG]"
    " [--trace OUT.json] [--time-scale X] [--queue N] [--queue-full no-ack|ack-drop]"
    " [--drop-rate P] [--corrupt-rate P] [--corrupt-gap BYTES] [--reply-delay MIN_MS[:MAX_MS]]"
    " [--disconnect-after N] [--alarm-after N] [--alarm-code C] [--seed S]\n";

// --help: what the simulated arm is, then the usage (help2man makes the man page from it).
constexpr const char* kHelp =
    "A simulated Dobot Magician on a pseudo-terminal: prints the port's path, answers the Dobot\n"
    "protocol like the device, runs its queue in simulated time and paints the paper with its own\n"
    "brush (--brush), which the planner does not know. SIGINT or SIGTERM writes the paper, the\n"
    "photo and the trace and ends it.\n";

[[noreturn]] void usage_error(const std::string& message) {
  std::cerr << "dobot-sim: " << message << '\n' << kUsage;
  std::exit(2);
}

double number(const std::string& flag, const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || !end || *end || !(v >= lo && v <= hi))
    usage_error(flag + ": '" + text + "' must be a number in [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "]");
  return v;
}

// --help or --version anywhere on the line: prints it and says so.
bool printed_help_or_version(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::cout << kUsage << '\n' << kHelp;
      return true;
    }
    if (a == "--version") {
      std::cout << "dobot-sim " SUIBOKU_VERSION "\n";
      return true;
    }
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace suiboku;
  if (printed_help_or_version(argc, argv)) return 0;
  dobot::SimSessionOptions o;
  std::string calibration, brush;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error(a + " needs a value");
      return argv[++i];
    };
    const auto count = [&] { return static_cast<std::uint64_t>(number(a, value(), 1, 1e15)); };
    if (a == "--link")
      o.link = value();
    else if (a == "--calibration")
      calibration = value();
    else if (a == "--brush")
      brush = value();
    else if (a == "--paper")
      o.paper_png = value();
    else if (a == "--dpi")
      o.dpi = static_cast<float>(number(a, value(), 10, 1200));
    else if (a == "--photo")
      o.photo_jpg = value();
    else if (a == "--photo-tilt")
      o.photo.tilt_deg = number(a, value(), 0.0, 60.0);
    else if (a == "--trace")
      o.trace_json = value();
    else if (a == "--time-scale")
      o.time_scale = number(a, value(), 0.01, 10000.0);
    else if (a == "--queue")
      o.device.queue_capacity = static_cast<std::size_t>(number(a, value(), 1, 1024));
    else if (a == "--queue-full") {
      const std::string m = value();
      if (m == "no-ack")
        o.device.when_full = dobot::QueueFullMode::NoAck;
      else if (m == "ack-drop")
        o.device.when_full = dobot::QueueFullMode::AckAndDrop;
      else
        usage_error("--queue-full: '" + m + "' must be no-ack or ack-drop");
    } else if (a == "--drop-rate")
      o.wire.drop_rate = number(a, value(), 0.0, 0.5);
    else if (a == "--corrupt-rate")
      o.wire.corrupt_rate = number(a, value(), 0.0, 0.5);
    else if (a == "--corrupt-gap")
      o.wire.corrupt_min_gap = static_cast<std::size_t>(number(a, value(), 0, 1e6));
    else if (a == "--reply-delay") {
      const std::string v = value();
      const auto colon = v.find(':');
      o.wire.reply_delay_min_ms = number(a, v.substr(0, colon), 0.0, 60000.0);
      o.wire.reply_delay_max_ms = colon == std::string::npos
                                      ? o.wire.reply_delay_min_ms
                                      : number(a, v.substr(colon + 1), 0.0, 60000.0);
      if (o.wire.reply_delay_max_ms < o.wire.reply_delay_min_ms)
        usage_error("--reply-delay: MAX_MS must not be below MIN_MS");
    } else if (a == "--disconnect-after")
      o.disconnect_after = count();
    else if (a == "--alarm-after")
      o.device.inject_alarm_after = count();
    else if (a == "--alarm-code")
      o.device.inject_alarm_code = static_cast<int>(number(a, value(), 0, 255));
    else if (a == "--seed")
      o.wire.seed = o.seed = static_cast<std::uint64_t>(number(a, value(), 0, 1e15));
    else
      usage_error("unknown option " + a);
  }
  try {
    if (!calibration.empty()) o.calibration = load_calibration(calibration);
    if (!brush.empty()) o.brush = load_brush_truth(brush, o.calibration);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::signal(SIGPIPE, SIG_IGN);  // a reader that stopped listening to the printed paths
    dobot::run_sim_session(o, stop, std::cout);
  } catch (const Error& e) {
    std::cerr << "dobot-sim: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
