// One drawing, journalled and resumable (what `suiboku-cli draw` and the GUI's robot panel both
// run): a RobotProgram drawn through DobotClient (dobot/client.hpp) with the journal
// (core/planning/draw_journal.hpp) written atomically at the start, after each finished stroke and
// at the end — recording only what the arm's verified executed index proves; with `resume`, the
// journal's program continued after waiting for the arm and re-verifying how far it got
// (core/planning/resume.hpp): an arm that restarted (its clock or its index began again) proves
// nothing, and the drawing goes on from the journal's last proven stroke.
//
// A stuck queue, or a link that stopped answering while the port stays open, is recovered in the
// session (up to max_recoveries times): force-stop, clear, clear alarms, re-home if the arm lost
// steps, and continue from the first unproven motion. Only a failure after which the journal
// can continue the drawing says "run the same command with --resume".
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "core/planning/robot_program.hpp"
#include "core/robot/calibration.hpp"
#include "dobot/client.hpp"

namespace suiboku::dobot {

struct DrawSessionOptions {
  ClientOptions client;
  std::filesystem::path journal;
  bool resume = false;
  bool home = false;
  int max_recoveries = 3;
  double resume_wait_s = 60.0;  // a resume's wait for the arm, without progress
};

struct DrawSessionEvents {
  std::function<void(DobotClient&)> client_ready;  // keep it to pause or stop from elsewhere
  std::function<void(const std::string&)> note;    // "resuming after …", alarms cleared
  // Progress, strokes finished of all, and where the arm is (the last executed motion's target).
  std::function<void(const DrawProgress&, int strokes_done, int strokes,
                     const Eigen::Vector3d& arm_at)>
      progress;
};

struct DrawSessionResult {
  DrawOutcome outcome = DrawOutcome::Finished;
  bool already_complete = false;
  int recoveries = 0;
  LinkStats stats;
  int strokes_done = 0, strokes = 0;
  std::size_t motions = 0;
  double estimated_s = 0.0;
};

// Throws Error; a failure the journal can continue from names the journal and says to resume. A
// resume whose journal is missing or of another program is refused (naming both hashes).
DrawSessionResult run_draw_session(Link& link, const RobotProgram& program,
                                   const Calibration& calibration,
                                   const DrawSessionOptions& options,
                                   const DrawSessionEvents& events = {});

// The journal's state, if it is a journal of `program` that is not complete.
struct ResumableDrawing {
  int strokes_done = 0, strokes = 0;
};
std::optional<ResumableDrawing> resumable_drawing(const std::filesystem::path& journal,
                                                  const RobotProgram& program);

}  // namespace suiboku::dobot
