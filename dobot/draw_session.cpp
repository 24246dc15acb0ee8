#include "dobot/draw_session.hpp"

#include <algorithm>

#include "core/base/error.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/file_hash.hpp"
#include "core/io/text_file.hpp"
#include "core/robot/draw_journal.hpp"
#include "core/robot/resume.hpp"

namespace suiboku::dobot {
namespace {

int strokes_before(const RobotProgram& p, std::size_t done) {
  const std::vector<bool> ends = stroke_ends(p);
  return static_cast<int>(std::count(ends.begin(), ends.begin() + static_cast<long>(done), true));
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
  DrawSessionResult result;
  result.strokes = journal.strokes;
  if (o.resume) {
    const DrawJournal before = parse_journal(read_text_file(o.journal), journal_path);
    if (before.program_sha256 != journal.program_sha256)
      throw Error(journal_path + ": program_sha256: the journal is of another program (" +
                  before.program_sha256 + "), this one is " + journal.program_sha256 +
                  "; not resuming");
    if (before.complete) {
      result.already_complete = true;
      result.strokes_done = result.strokes;
      return result;
    }
    journal = before;
  }
  DobotClient client(link, o.client);
  RobotProgram to_draw = journal.program;
  std::vector<long> origin;
  if (o.resume) {
    client.set_capacity(journal.session.capacity);
    client.wait_until_idle(60.0);
    const std::uint64_t executed = client.executed_index();
    const std::size_t done = motions_done(journal, executed);
    const bool counted = executed > journal.session.base_index;
    for (const int a : client.alarms())
      if (ev.note) ev.note("the Dobot had alarm " + alarm_name(a) + " latched; clearing it");
    ResumedProgram r = resume_program(journal.program, done, client.position(), c);
    journal.done_motions = done;
    journal.finished_strokes = strokes_before(journal.program, done);
    if (ev.note)
      ev.note("resuming after " + std::to_string(journal.finished_strokes) + " of " +
              std::to_string(journal.strokes) + " strokes (" + std::to_string(done) + " of " +
              std::to_string(journal.program.motions.size()) + " motions done" +
              (counted ? ", as the Dobot counted" : ", per the journal") + ")");
    to_draw = std::move(r.program);
    origin = std::move(r.origin);
  } else {
    for (std::size_t i = 0; i < to_draw.motions.size(); ++i) origin.push_back(static_cast<long>(i));
  }
  const auto save = [&] { write_file_atomically(o.journal, journal_to_json(journal)); };
  client.connect(c);
  if (o.home) client.home(to_draw.motions.front().target);
  if (ev.client_ready) ev.client_ready(client);
  DrawListener listener;
  listener.started = [&](std::uint64_t base, const std::vector<std::uint64_t>& last_frame) {
    journal.session = {base, client.capacity(), origin, last_frame};
    save();
  };
  listener.stroke_finished = [&](std::size_t done) {
    const long k = origin[done - 1];
    if (k < 0) return;
    journal.done_motions = std::max(journal.done_motions, static_cast<std::size_t>(k) + 1);
    journal.finished_strokes = strokes_before(journal.program, journal.done_motions);
    save();
  };
  listener.progress = [&](const DrawProgress& p) {
    if (!ev.progress) return;
    const Eigen::Vector3d at =
        p.motions_done ? to_draw.motions[p.motions_done - 1].target : to_draw.motions[0].target;
    ev.progress(p, journal.finished_strokes, journal.strokes, at);
  };
  try {
    result.outcome = client.draw(to_draw, c, listener);
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + "\n" + journal_path + " records " +
                std::to_string(journal.finished_strokes) + " of " +
                std::to_string(journal.strokes) + " strokes finished");
  }
  result.stats = client.stats();
  result.motions = to_draw.motions.size();
  result.estimated_s = to_draw.summary.time_s;
  if (result.outcome == DrawOutcome::Finished) {
    journal.done_motions = journal.program.motions.size();
    journal.finished_strokes = journal.strokes;
    journal.complete = true;
    save();
  }
  result.strokes_done = journal.finished_strokes;
  return result;
}

}  // namespace suiboku::dobot
