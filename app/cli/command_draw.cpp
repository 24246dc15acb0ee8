// suiboku-cli draw PROJECT|PROGRAM.json --port PATH [--resume] [--journal FILE] [--home]
//   [--in-flight N] [--reply-timeout-ms MS] [--calibration FILE] [--order travel|artist]
//   [--keep-direction]
// Draws on a Dobot Magician — a real one on its serial port, or dobot-sim's pseudo-terminal — a
// project's program (planned as `plan` does) or a program `plan` wrote, after checking every
// target: an unsafe program sends no byte. Progress and ETA go to stderr. The journal (default
// INPUT.journal, core/planning/draw_journal.hpp) is written when the drawing starts and after each
// finished stroke; after any interruption `--resume` continues from the first unfinished stroke
// (core/planning/resume.hpp). Ctrl-C pauses at the next stroke end, a second Ctrl-C stops the arm
// at once — at any moment, a resume's wait for the arm included — and the command exits with 3.
// Errors say what happened: a port that cannot open or is not a Magician, and only a failure the
// journal can continue from says to run the command again with --resume.
#include <atomic>
#include <cmath>
#include <csignal>
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/plan_options.hpp"
#include "core/base/error.hpp"
#include "core/io/data_files.hpp"
#include "core/io/text_file.hpp"
#include "dobot/draw_session.hpp"

namespace suiboku::cli {
namespace {

std::atomic<dobot::DobotClient*> active_client{nullptr};
std::atomic<int> interrupts{0};

// The first Ctrl-C pauses, the second stops; one that comes before the client exists is applied
// as soon as it does.
void apply_interrupts(dobot::DobotClient& c) {
  const int n = interrupts.load();
  if (n >= 1) c.request_pause();
  if (n >= 2) c.emergency_stop();
}

void on_interrupt(int) {
  interrupts.fetch_add(1);
  if (dobot::DobotClient* c = active_client.load()) apply_interrupts(*c);
}

struct DrawInput {
  Calibration calibration;
  RobotProgram program;
};

DrawInput draw_input(const Arguments& args) {
  const std::string& path = args.positional()[0];
  const std::string text = read_text_file(path);
  // A program says so; one that lost its version but has motions is still named as a program.
  const auto has = [&](const char* key) { return text.find(key) != std::string::npos; };
  if (has("\"suiboku_program\"") || (has("\"motions\"") && !has("\"suiboku_project\""))) {
    DrawInput in;
    in.calibration =
        load_calibration(args.value(kCalibrationOption).value_or(default_calibration_path()));
    in.program = parse_program(text, path);
    for (std::size_t k = 0; k < in.program.motions.size(); ++k) {
      const Motion& m = in.program.motions[k];
      check_motion(m, in.calibration,
                   path + ": motion " + std::to_string(k) + " (" + std::string(enum_name(m.kind)) +
                       (m.stroke_id ? ", stroke " + std::to_string(m.stroke_id) : "") + ")");
    }
    return in;
  }
  const PlanInputs plan = plan_inputs_from_arguments(args);
  return {plan.calibration,
          plan_program(plan.project.project.strokes, plan.calibration, plan.options)};
}

void print_drawn(const dobot::DrawSessionResult& r, const std::string& port) {
  const dobot::LinkStats& st = r.stats;
  std::cout << "drew " << r.strokes << " strokes (" << r.motions << " motions) on " << port
            << "; estimated " << r.estimated_s << " s; link: " << st.timeouts << " timeouts, "
            << st.lost_acks << " lost acks reconciled, " << st.resent
            << " commands resent that the Dobot never took, " << st.stale_replies
            << " late replies discarded, " << st.implausible << " implausible replies refused, "
            << st.readback_mismatches << " parameter sets sent again after a read-back, "
            << r.recoveries << " stuck-queue recoveries\n";
}

dobot::DrawSessionOptions session_options(const Arguments& args, const std::string& journal) {
  dobot::ClientOptions client_options;
  client_options.max_in_flight =
      static_cast<int>(args.number(kInFlightOption).value_or(client_options.max_in_flight));
  client_options.reply_timeout_ms =
      static_cast<int>(args.number(kReplyTimeoutOption).value_or(client_options.reply_timeout_ms));
  dobot::DrawSessionOptions options;
  options.client = client_options;
  options.journal = journal;
  options.resume = args.has(kResumeOption);
  options.home = args.has(kHomeOption);
  return options;
}

// Hands the client to the Ctrl-C handler, notes to stderr and a progress bar redrawn on stderr
// whenever the percentage changes (last_percent remembers the one shown).
dobot::DrawSessionEvents session_events(int& last_percent) {
  dobot::DrawSessionEvents events;
  events.client_ready = [](dobot::DobotClient& c) {
    active_client = &c;
    apply_interrupts(c);
  };
  events.note = [](const std::string& n) { std::cerr << "suiboku-cli: " << n << '\n'; };
  events.progress = [&last_percent](const dobot::DrawProgress& p, int done, int strokes,
                                    const Eigen::Vector3d&) {
    const int percent =
        static_cast<int>(100 * p.motions_done / std::max<std::size_t>(p.motions, 1));
    if (percent == last_percent) return;
    last_percent = percent;
    const std::string bar(static_cast<std::size_t>(percent / 4), '#');
    std::cerr << "\r[" << bar << std::string(25 - bar.size(), '.') << "] " << percent << " %, "
              << done << " of " << strokes << " strokes, about "
              << static_cast<int>(std::ceil(p.estimated_left_s)) << " s left   " << std::flush;
  };
  return events;
}

// What the session's end tells the user, and the exit status: 3 when it can be resumed.
int report_outcome(const dobot::DrawSessionResult& r, const std::string& port,
                   const std::string& journal_path) {
  if (r.already_complete) {
    std::cout << "the drawing in " << journal_path << " is already complete\n";
    return 0;
  }
  std::cerr << '\n';
  if (r.outcome != dobot::DrawOutcome::Finished) {
    std::cout << (r.outcome == dobot::DrawOutcome::Paused ? "paused" : "stopped") << " after "
              << r.strokes_done << " of " << r.strokes << " strokes; continue with --resume"
              << " (journal " << journal_path << ")\n";
    return 3;
  }
  print_drawn(r, port);
  return 0;
}

}  // namespace

int run_draw(const Arguments& args) {
  // From here on Ctrl-C pauses (then stops) instead of killing: planning included.
  interrupts = 0;
  std::signal(SIGINT, on_interrupt);
  struct Restore {
    ~Restore() {
      active_client = nullptr;
      std::signal(SIGINT, SIG_DFL);
    }
  } restore;

  if (args.positional().size() != 1)
    throw UsageError("draw needs exactly one PROJECT or PROGRAM.json file");
  const std::string port = args.required(kPortOption);
  const std::string journal_path =
      args.value(kJournalOption).value_or(args.positional()[0] + ".journal");
  const dobot::DrawSessionOptions options = session_options(args, journal_path);
  // Planned (or read) and checked in full before the port is even opened.
  const DrawInput in = draw_input(args);
  int last_percent = -1;
  const dobot::DrawSessionEvents events = session_events(last_percent);
  const auto link = dobot::open_link(port);
  if (interrupts > 0) {
    std::cout << "interrupted before drawing: nothing was sent to " << port << "\n";
    return 3;
  }
  dobot::DrawSessionResult r;
  try {
    r = dobot::run_draw_session(*link, in.program, in.calibration, options, events);
  } catch (const Error&) {
    std::cerr << '\n';
    throw;
  }
  return report_outcome(r, port, journal_path);
}

}  // namespace suiboku::cli
