// One drawing, journalled and resumable (what `suiboku-cli draw` and the GUI's robot panel both
// run): a RobotProgram drawn through DobotClient (dobot/client.hpp) with the journal
// (core/robot/draw_journal.hpp) written atomically at the start, after each finished stroke and at
// the end; with `resume`, the journal's program continued after waiting for the arm and reading how
// far it got (core/robot/resume.hpp).
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "core/robot/calibration.hpp"
#include "core/robot/robot_program.hpp"
#include "dobot/client.hpp"

namespace suiboku::dobot {

struct DrawSessionOptions {
  ClientOptions client;
  std::filesystem::path journal;
  bool resume = false;
  bool home = false;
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
  LinkStats stats;
  int strokes_done = 0, strokes = 0;
  std::size_t motions = 0;
  double estimated_s = 0.0;
};

// Throws Error; a failure during the drawing names the journal and how to continue. A resume
// whose journal is of another program is refused (naming both hashes).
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
