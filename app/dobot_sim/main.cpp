// The simulated Dobot Magician on a pseudo-terminal (dobot/sim_session.hpp): prints the port's
// path, answers the Dobot protocol like the device, runs its queue in simulated time, paints the
// calibrated paper with the brush, and on SIGINT / SIGTERM writes the paper and the trace.
// --brush: the arm's own truth (dobot/brush_truth.hpp) — its brush's width curve, the tip's
// touch height, the true paper plane and ink stones — painted with instead of the calibration.
// --photo: the paper as a phone photographs it (core/ink/phone_photo.hpp), JPEG, on exit too;
// --photo-tilt DEG (default 12) tilts the camera from straight above.
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "app/dobot_sim/sim_options.hpp"
#include "core/base/error.hpp"
#include "core/robot/calibration.hpp"
#include "dobot/brush_truth.hpp"
#include "dobot/sim_session.hpp"

namespace {

std::atomic<bool> stop{false};
void on_signal(int) {
  stop = true;
}

using namespace suiboku::sim;

std::string usage() {
  std::vector<std::string> words{"usage: dobot-sim"};
  for (const suiboku::OptionSpec* o : sim_options()) words.push_back(suiboku::option_synopsis(*o));
  return suiboku::wrap_words(words, 8);
}

// --help: the usage, what the simulated arm is, each option (help2man makes the man page of it).
std::string help() {
  std::string out = usage() +
                    "\nA simulated Dobot Magician on a pseudo-terminal: prints the port's path, "
                    "answers the Dobot\nprotocol like the device, runs its queue in simulated "
                    "time and paints the paper with its own\nbrush (--brush), which the planner "
                    "does not know. SIGINT or SIGTERM writes the paper, the\nphoto and the trace "
                    "and ends it.\n\noptions:\n";
  for (const suiboku::OptionSpec* o : sim_options()) out += suiboku::option_help_line(*o);
  return out;
}

[[noreturn]] void usage_error(const std::string& message) {
  std::cerr << "dobot-sim: " << message << '\n' << usage();
  std::exit(2);
}

double number(const suiboku::OptionSpec& o, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  suiboku::OptionSpec as_number = o;  // a Text option's parts ("MIN:MAX") are numbers too
  as_number.kind = o.kind == suiboku::OptionKind::Integer ? o.kind : suiboku::OptionKind::Real;
  if (text.empty() || !end || *end || !o.range.contains(v))
    usage_error(std::string(o.flag) + ": '" + text + "' must be " +
                suiboku::describe_values(as_number));
  return v;
}

// --help or --version anywhere on the line: prints it and says so.
bool printed_help_or_version(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::cout << help();
      return true;
    }
    if (a == "--version") {
      std::cout << "dobot-sim " SUIBOKU_VERSION "\n";
      return true;
    }
  }
  return false;
}

// The command line, read left to right; i is the word being read.
struct Words {
  int argc;
  char** argv;
  int i = 1;

  // The word after option `a`, its value.
  std::string value(const std::string& a) {
    if (i + 1 >= argc) usage_error(a + " needs a value");
    return argv[++i];
  }
};

suiboku::dobot::QueueFullMode queue_full_mode(const std::string& m) {
  if (m == "no-ack") return suiboku::dobot::QueueFullMode::NoAck;
  if (m == "ack-drop") return suiboku::dobot::QueueFullMode::AckAndDrop;
  usage_error("--queue-full: '" + m + "' must be no-ack or ack-drop");
}

// --reply-delay MIN_MS[:MAX_MS]: one value is a fixed delay.
void set_reply_delay(suiboku::dobot::SimSessionOptions& o, const std::string& v) {
  const auto colon = v.find(':');
  o.wire.reply_delay_min_ms = number(kReplyDelayOption, v.substr(0, colon));
  o.wire.reply_delay_max_ms = colon == std::string::npos
                                  ? o.wire.reply_delay_min_ms
                                  : number(kReplyDelayOption, v.substr(colon + 1));
  if (o.wire.reply_delay_max_ms < o.wire.reply_delay_min_ms)
    usage_error("--reply-delay: MAX_MS must not be below MIN_MS");
}

// The options of what the arm writes and how fast it runs; false when `a` is none of them.
bool set_output_option(const std::string& a, Words& w, suiboku::dobot::SimSessionOptions& o) {
  if (a == kLinkOption.flag)
    o.link = w.value(a);
  else if (a == kPaperOption.flag)
    o.paper_png = w.value(a);
  else if (a == kDpiOption.flag)
    o.dpi = static_cast<float>(number(kDpiOption, w.value(a)));
  else if (a == kPhotoOption.flag)
    o.photo_jpg = w.value(a);
  else if (a == kPhotoTiltOption.flag)
    o.photo.tilt_deg = number(kPhotoTiltOption, w.value(a));
  else if (a == kTraceOption.flag)
    o.trace_json = w.value(a);
  else if (a == kTimeScaleOption.flag)
    o.time_scale = number(kTimeScaleOption, w.value(a));
  else
    return false;
  return true;
}

// The options of the device's queue and the faults it and the wire inject; false when `a` is
// none of them.
bool set_fault_option(const std::string& a, Words& w, suiboku::dobot::SimSessionOptions& o) {
  const auto count = [&](const suiboku::OptionSpec& spec) {
    return static_cast<std::uint64_t>(number(spec, w.value(a)));
  };
  if (a == kQueueOption.flag)
    o.device.queue_capacity = static_cast<std::size_t>(number(kQueueOption, w.value(a)));
  else if (a == kQueueFullOption.flag)
    o.device.when_full = queue_full_mode(w.value(a));
  else if (a == kDropRateOption.flag)
    o.wire.drop_rate = number(kDropRateOption, w.value(a));
  else if (a == kCorruptRateOption.flag)
    o.wire.corrupt_rate = number(kCorruptRateOption, w.value(a));
  else if (a == kCorruptGapOption.flag)
    o.wire.corrupt_min_gap = static_cast<std::size_t>(number(kCorruptGapOption, w.value(a)));
  else if (a == kReplyDelayOption.flag)
    set_reply_delay(o, w.value(a));
  else if (a == kDisconnectAfterOption.flag)
    o.disconnect_after = count(kDisconnectAfterOption);
  else if (a == kAlarmAfterOption.flag)
    o.device.inject_alarm_after = count(kAlarmAfterOption);
  else if (a == kAlarmCodeOption.flag)
    o.device.inject_alarm_code = static_cast<int>(number(kAlarmCodeOption, w.value(a)));
  else if (a == kSeedOption.flag)
    o.wire.seed = o.seed = static_cast<std::uint64_t>(number(kSeedOption, w.value(a)));
  else
    return false;
  return true;
}

// Reads the calibration and the brush, then runs the arm until SIGINT or SIGTERM.
int run(suiboku::dobot::SimSessionOptions& o, const std::string& calibration,
        const std::string& brush) {
  try {
    if (!calibration.empty()) o.calibration = suiboku::load_calibration(calibration);
    if (!brush.empty()) o.brush = suiboku::load_brush_truth(brush, o.calibration);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::signal(SIGPIPE, SIG_IGN);  // a reader that stopped listening to the printed paths
    suiboku::dobot::run_sim_session(o, stop, std::cout);
  } catch (const suiboku::Error& e) {
    std::cerr << "dobot-sim: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace suiboku;
  if (printed_help_or_version(argc, argv)) return 0;
  dobot::SimSessionOptions o;
  std::string calibration, brush;
  for (Words w{argc, argv}; w.i < argc; ++w.i) {
    const std::string a = argv[w.i];
    if (a == kCalibrationOption.flag)
      calibration = w.value(a);
    else if (a == kBrushOption.flag)
      brush = w.value(a);
    else if (!set_output_option(a, w, o) && !set_fault_option(a, w, o))
      usage_error("unknown option " + a);
  }
  return run(o, calibration, brush);
}
