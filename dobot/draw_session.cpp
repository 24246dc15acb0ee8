#include "dobot/draw_session.hpp"

#include <algorithm>

#include "core/base/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/file_hash.hpp"
#include "core/io/text_file.hpp"
#include "core/planning/draw_journal.hpp"
#include "core/planning/resume.hpp"

namespace suiboku::dobot {
namespace {

int strokes_before(const RobotProgram& p, std::size_t done) {
  const std::vector<bool> ends = stroke_ends(p);
  return static_cast<int>(std::count(ends.begin(), ends.begin() + static_cast<long>(done), true));
}

bool lost_steps(const std::vector<int>& alarms) {
  return std::any_of(alarms.begin(), alarms.end(), [](int a) { return a >= 0x50 && a <= 0x53; });
}

// One session's state: the journal, the client, and what the current run of frames is.
class Session {
 public:
  Session(Link& link, const Calibration& c, const DrawSessionOptions& o,
          const DrawSessionEvents& ev, DrawJournal journal)
      : c_(c), o_(o), ev_(ev), journal_(std::move(journal)), client_(link, o.client) {
    if (ev_.client_ready) ev_.client_ready(client_);
  }
  DrawSessionResult run();

 private:
  void note(const std::string& n) const {
    if (ev_.note) ev_.note(n);
  }
  void save() {
    write_file_atomically(o_.journal, journal_to_json(journal_));
    journal_written_ = true;
  }
  std::optional<DrawOutcome> await_arm();
  std::size_t proven_done(const std::string& why);
  DrawOutcome draw_from(std::size_t done, bool home);
  DrawListener listener();
  [[noreturn]] void fail(const Error& e) const;

  const Calibration& c_;
  const DrawSessionOptions& o_;
  const DrawSessionEvents& ev_;
  DrawJournal journal_;
  DobotClient client_;
  RobotProgram to_draw_;
  std::vector<long> origin_;
  bool journal_written_ = false;
  int recoveries_ = 0;
};

std::optional<DrawOutcome> Session::await_arm() {
  const DrawSession& s = journal_.session;
  client_.set_capacity(s.capacity);
  client_.set_index_bound(s.base_index + (s.last_frame.empty() ? 0 : s.last_frame.back() + 1));
  note("waiting for the Dobot to finish what it had queued");
  if (!client_.wait_until_idle(o_.resume_wait_s))
    return client_.stop_requested() ? DrawOutcome::Stopped : DrawOutcome::Paused;
  return std::nullopt;
}

std::size_t Session::proven_done(const std::string& why) {
  const DrawSession& s = journal_.session;
  // Re-verify against the arm: a restarted one (its clock went back, or its count is behind the
  // session's start) proves nothing beyond the journal.
  const std::uint32_t clock = client_.device_time_ms();
  const std::uint64_t executed = client_.executed_index();
  const bool restarted = clock < s.device_time_ms || executed < s.base_index;
  const std::size_t done = restarted ? journal_.done_motions : motions_done(journal_, executed);
  for (const int a : client_.alarms())
    note("the Dobot had alarm " + alarm_name(a) + " latched; clearing it");
  journal_.done_motions = done;
  journal_.finished_strokes = strokes_before(journal_.program, done);
  note(why + " after " + std::to_string(journal_.finished_strokes) + " of " +
       std::to_string(journal_.strokes) + " strokes (" + std::to_string(done) + " of " +
       std::to_string(journal_.program.motions.size()) + " motions done" +
       (restarted ? ", per the journal: the Dobot restarted since" : ", as the Dobot counted") +
       ")");
  return done;
}

DrawListener Session::listener() {
  DrawListener l;
  l.started = [this](std::uint64_t base, const std::vector<std::uint64_t>& last_frame) {
    journal_.session = {base, client_.capacity(), client_.device_time_ms(), origin_, last_frame};
    save();
  };
  l.stroke_finished = [this](std::size_t done) {
    const long k = origin_[done - 1];
    if (k < 0) return;
    journal_.done_motions = std::max(journal_.done_motions, static_cast<std::size_t>(k) + 1);
    journal_.finished_strokes = strokes_before(journal_.program, journal_.done_motions);
    save();
  };
  l.progress = [this](const DrawProgress& p) {
    if (!ev_.progress) return;
    const Eigen::Vector3d at =
        p.motions_done ? to_draw_.motions[p.motions_done - 1].target : to_draw_.motions[0].target;
    ev_.progress(p, journal_.finished_strokes, journal_.strokes, at);
  };
  return l;
}

DrawOutcome Session::draw_from(std::size_t done, bool home) {
  if (!client_.connect(c_))
    return client_.stop_requested() ? DrawOutcome::Stopped : DrawOutcome::Paused;
  ResumedProgram r = resume_program(journal_.program, done, client_.position(), c_);
  to_draw_ = std::move(r.program);
  origin_ = std::move(r.origin);
  if (to_draw_.motions.empty()) return DrawOutcome::Finished;
  if (home && !client_.home(to_draw_.motions.front().target))
    return client_.stop_requested() ? DrawOutcome::Stopped : DrawOutcome::Paused;
  return client_.draw(to_draw_, c_, listener());
}

void Session::fail(const Error& e) const {
  std::string message = e.what();
  const DrawFailure f = client_.failure();
  if (journal_written_ && f != DrawFailure::Refused) {
    message += "\n" + o_.journal.string() + " records " +
               std::to_string(journal_.finished_strokes) + " of " +
               std::to_string(journal_.strokes) + " strokes finished; ";
    message += f == DrawFailure::Alarm
                   ? "once the alarm's cause is fixed, run the same command with --resume"
               : f == DrawFailure::Stuck
                   ? "the Dobot's queue stayed stuck: check the arm, then run the same command "
                     "with --resume"
                   : "the connection was lost: run the same command with --resume to continue";
  }
  throw Error(message);
}

DrawSessionResult Session::run() {
  DrawSessionResult result;
  result.strokes = journal_.strokes;
  std::size_t done = 0;
  bool home = o_.home;
  try {
    if (o_.resume) {
      journal_written_ = true;
      if (const auto interrupted = await_arm()) {
        result.outcome = *interrupted;
        result.strokes_done = journal_.finished_strokes;
        return result;
      }
      done = proven_done("resuming");
    }
    while (true) {
      try {
        result.outcome = draw_from(done, home);
        break;
      } catch (const Error& e) {
        const DrawFailure f = client_.failure();
        if (recoveries_ >= o_.max_recoveries ||
            (f != DrawFailure::Stuck && f != DrawFailure::Silent))
          throw;
        if (!journal_written_) throw;
        ++recoveries_;
        note(std::string(e.what()) + "; recovering (force-stop, clear, continue)");
        client_.force_stop();
        const std::vector<int> alarms = client_.alarms();
        home = home || lost_steps(alarms);
        done = proven_done("continuing");
      }
    }
  } catch (const Error& e) {
    fail(e);
  }
  result.recoveries = recoveries_;
  result.stats = client_.stats();
  result.motions = to_draw_.motions.size();
  result.estimated_s = to_draw_.summary.time_s;
  if (result.outcome == DrawOutcome::Finished) {
    journal_.done_motions = journal_.program.motions.size();
    journal_.finished_strokes = journal_.strokes;
    journal_.complete = true;
    save();
  }
  result.strokes_done = journal_.finished_strokes;
  return result;
}

}  // namespace

std::optional<ResumableDrawing> resumable_drawing(const std::filesystem::path& path,
                                                  const RobotProgram& program) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  try {
    const DrawJournal j = parse_journal(read_text_file(path), path.string());
    if (j.complete || j.program_sha256 != sha256_bytes(program_to_json(program)))
      return std::nullopt;
    return ResumableDrawing{j.finished_strokes, j.strokes};
  } catch (const Error&) {
    return std::nullopt;
  }
}

DrawSessionResult run_draw_session(Link& link, const RobotProgram& program, const Calibration& c,
                                   const DrawSessionOptions& o, const DrawSessionEvents& ev) {
  const std::string journal_path = o.journal.string();
  DrawJournal journal;
  journal.program = program;
  journal.program_sha256 = sha256_bytes(program_to_json(program));
  journal.strokes = strokes_before(program, program.motions.size());
  if (o.resume) {
    const DrawJournal before = parse_journal(read_text_file(o.journal), journal_path);
    if (before.program_sha256 != journal.program_sha256)
      throw Error(journal_path + ": program_sha256: the journal is of another program (" +
                  before.program_sha256 + "), this one is " + journal.program_sha256 +
                  "; not resuming");
    if (before.complete) {
      DrawSessionResult result;
      result.already_complete = true;
      result.strokes = result.strokes_done = journal.strokes;
      return result;
    }
    journal = before;
  }
  return Session(link, c, o, ev, std::move(journal)).run();
}

}  // namespace suiboku::dobot
