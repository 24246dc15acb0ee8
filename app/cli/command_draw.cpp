// suiboku-cli draw PROJECT|PROGRAM.json --port PATH [--resume] [--journal FILE] [--home]
//   [--in-flight N] [--reply-timeout-ms MS] [--calibration FILE] [--order travel|artist]
//   [--keep-direction]
// Draws on a Dobot Magician — a real one on its serial port, or dobot-sim's pseudo-terminal — a
// project's program (planned as `plan` does) or a program `plan` wrote, after checking every
// target: an unsafe program sends no byte. Progress and ETA go to stderr. The journal (default
// INPUT.journal, core/draw_journal.hpp) is written when the drawing starts and after each
// finished stroke; after any interruption `--resume` continues from the first unfinished stroke
// (core/resume.hpp). Ctrl-C pauses at the next stroke end, a second Ctrl-C stops the arm at once.
#include <atomic>
#include <cmath>
#include <csignal>
#include <iostream>

#include "app/cli/arguments.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/plan_options.hpp"
#include "core/atomic_file.hpp"
#include "core/draw_journal.hpp"
#include "core/error.hpp"
#include "core/file_hash.hpp"
#include "core/resume.hpp"
#include "core/text_file.hpp"
#include "dobot/client.hpp"

namespace suiboku::cli {
namespace {

std::atomic<dobot::DobotClient*> active_client{nullptr};
std::atomic<int> interrupts{0};

void on_interrupt(int) {
  dobot::DobotClient* c = active_client.load();
  if (!c) return;
  if (interrupts.fetch_add(1) == 0)
    c->request_pause();
  else
    c->emergency_stop();
}

struct DrawInput {
  Calibration calibration;
  RobotProgram program;
};

DrawInput draw_input(const Arguments& args) {
  const std::string& path = args.positional()[0];
  const std::string text = read_text_file(path);
  if (text.find("\"suiboku_program\"") != std::string::npos) {
    DrawInput in;
    in.calibration =
        load_calibration(args.value("--calibration").value_or(SUIBOKU_DEFAULT_CALIBRATION));
    in.program = parse_program(text, path);
    for (std::size_t k = 0; k < in.program.motions.size(); ++k) {
      const Motion& m = in.program.motions[k];
      check_motion(m, in.calibration,
                   path + ": motion " + std::to_string(k) + " (" +
                       std::string(motion_kind_name(m.kind)) +
                       (m.stroke_id ? ", stroke " + std::to_string(m.stroke_id) : "") + ")");
    }
    return in;
  }
  const PlanInputs plan = plan_inputs_from_arguments(args);
  return {plan.calibration,
          plan_program(plan.project.project.strokes, plan.calibration, plan.options)};
}

int strokes_before(const RobotProgram& p, std::size_t done) {
  const std::vector<bool> ends = stroke_ends(p);
  return static_cast<int>(std::count(ends.begin(), ends.begin() + static_cast<long>(done), true));
}

}  // namespace

int run_draw(int argc, char** argv) {
  std::vector<Flag> flags = plan_flags();
  flags.insert(flags.end(), {{"--port", true},
                             {"--in-flight", true},
                             {"--resume", false},
                             {"--journal", true},
                             {"--home", false},
                             {"--reply-timeout-ms", true}});
  const Arguments args(argc, argv, 2, flags);
  if (args.positional().size() != 1)
    throw UsageError("draw needs exactly one PROJECT or PROGRAM.json file");
  const std::string port = args.required("--port");
  const std::string journal_path =
      args.value("--journal").value_or(args.positional()[0] + ".journal");
  dobot::ClientOptions client_options;
  client_options.max_in_flight =
      static_cast<int>(args.number("--in-flight", 1, 32).value_or(client_options.max_in_flight));
  client_options.reply_timeout_ms = static_cast<int>(
      args.number("--reply-timeout-ms", 10, 60000).value_or(client_options.reply_timeout_ms));
  // Planned (or read) and checked in full before the port is even opened.
  const DrawInput in = draw_input(args);
  const Calibration& calibration = in.calibration;
  DrawJournal journal;
  journal.program = in.program;
  journal.program_sha256 = sha256_bytes(program_to_json(in.program));
  journal.strokes = strokes_before(in.program, in.program.motions.size());
  if (args.has("--resume")) {
    const DrawJournal before = parse_journal(read_text_file(journal_path), journal_path);
    if (before.program_sha256 != journal.program_sha256)
      throw Error(journal_path + ": program_sha256: the journal is of another program (" +
                  before.program_sha256 + "), " + args.positional()[0] + " now gives " +
                  journal.program_sha256 + "; not resuming");
    if (before.complete) {
      std::cout << "the drawing in " << journal_path << " is already complete\n";
      return 0;
    }
    journal = before;
  }

  const auto link = dobot::open_link(port);
  dobot::DobotClient client(*link, client_options);
  RobotProgram to_draw = journal.program;
  std::vector<long> origin;
  if (args.has("--resume")) {
    client.set_capacity(journal.session.capacity);
    client.wait_until_idle(60.0);
    const std::uint64_t executed = client.executed_index();
    const std::size_t done = motions_done(journal, executed);
    const bool counted = done != journal.done_motions || (executed > journal.session.base_index);
    for (const int a : client.alarms())
      std::cerr << "suiboku-cli: the Dobot had alarm " << dobot::alarm_name(a)
                << " latched; clearing it\n";
    ResumedProgram r = resume_program(journal.program, done, client.position(), calibration);
    journal.done_motions = done;
    journal.finished_strokes = strokes_before(journal.program, done);
    std::cerr << "resuming after " << journal.finished_strokes << " of " << journal.strokes
              << " strokes (" << done << " of " << journal.program.motions.size() << " motions done"
              << (counted ? ", as the Dobot counted" : ", per the journal") << ")\n";
    to_draw = std::move(r.program);
    origin = std::move(r.origin);
  } else {
    for (std::size_t i = 0; i < to_draw.motions.size(); ++i) origin.push_back(static_cast<long>(i));
  }
  const auto save = [&] { write_file_atomically(journal_path, journal_to_json(journal)); };
  client.connect(calibration);
  if (args.has("--home")) client.home(to_draw.motions.front().target);
  dobot::DrawListener listener;
  listener.started = [&](std::uint64_t base, const std::vector<std::uint64_t>& last_frame) {
    journal.session = {base, client.capacity(), origin, last_frame};
    save();
  };
  listener.stroke_finished = [&](std::size_t done) {
    const long o = origin[done - 1];
    if (o < 0) return;
    journal.done_motions = std::max(journal.done_motions, static_cast<std::size_t>(o) + 1);
    journal.finished_strokes = strokes_before(journal.program, journal.done_motions);
    save();
  };
  int last_percent = -1;
  listener.progress = [&](const dobot::DrawProgress& p) {
    const int percent =
        static_cast<int>(100 * p.motions_done / std::max<std::size_t>(p.motions, 1));
    if (percent == last_percent) return;
    last_percent = percent;
    const std::string bar(static_cast<std::size_t>(percent / 4), '#');
    std::cerr << "\r[" << bar << std::string(25 - bar.size(), '.') << "] " << percent << " %, "
              << journal.finished_strokes << " of " << journal.strokes << " strokes, about "
              << static_cast<int>(std::ceil(p.estimated_left_s)) << " s left   " << std::flush;
  };
  active_client = &client;
  std::signal(SIGINT, on_interrupt);
  dobot::DrawOutcome outcome;
  try {
    outcome = client.draw(to_draw, calibration, listener);
  } catch (const Error& e) {
    active_client = nullptr;
    std::cerr << '\n';
    throw Error(std::string(e.what()) + "\n" + journal_path + " records " +
                std::to_string(journal.finished_strokes) + " of " +
                std::to_string(journal.strokes) +
                " strokes finished; run the same command with --resume to continue");
  }
  active_client = nullptr;
  std::signal(SIGINT, SIG_DFL);
  std::cerr << '\n';
  const dobot::LinkStats& st = client.stats();
  if (outcome != dobot::DrawOutcome::Finished) {
    std::cout << (outcome == dobot::DrawOutcome::Paused ? "paused" : "stopped") << " after "
              << journal.finished_strokes << " of " << journal.strokes << " strokes; continue with "
              << "--resume (journal " << journal_path << ")\n";
    return 3;
  }
  journal.done_motions = journal.program.motions.size();
  journal.finished_strokes = journal.strokes;
  journal.complete = true;
  save();
  std::cout << "drew " << journal.strokes << " strokes (" << to_draw.motions.size()
            << " motions) on " << port << "; estimated " << to_draw.summary.time_s
            << " s; link: " << st.timeouts << " timeouts, " << st.lost_acks
            << " lost acks reconciled, " << st.resent
            << " commands resent that the Dobot never took, " << st.stale_replies
            << " late replies discarded\n";
  return 0;
}

}  // namespace suiboku::cli
