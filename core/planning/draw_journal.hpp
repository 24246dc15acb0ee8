// The drawing journal: what `draw` writes (atomically, core/io/atomic_file.hpp) when it starts,
// after each finished stroke and at the end, so `draw --resume` can continue any interrupted
// drawing (core/planning/resume.hpp) without drawing a stroke twice.
//
//   program          the program being drawn, whole (a resume draws exactly it)
//   program_sha256   of its JSON: a resume from a project that now plans differently is refused
//   done_motions     the original motions known executed (a stroke boundary, or the last point
//                    drawn); finished_strokes / strokes for people
//   session          the frames of the current run: the device's last taken index before its
//                    first frame (base_index), and for each of its motions the original motion it
//                    is (origin, −1 for a resume's own) and the index of its last frame, and the
//                    queue's capacity — so the Dobot's executed index, if it kept counting, says
//                    exactly how far it got — and the device's clock then (ms since power-on),
//                    so a resume can tell an arm that restarted, whose count began again
//
// done_motions only ever holds what the arm's verified executed index proved (dobot/client.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/planning/robot_program.hpp"

namespace suiboku {

struct DrawSession {
  std::uint64_t base_index = 0;
  std::size_t capacity = 32;              // the device's queue, as measured at connect
  std::uint32_t device_time_ms = 0;       // GetDeviceTime when the session started
  std::vector<long> origin;               // per session motion
  std::vector<std::uint64_t> last_frame;  // per session motion: frames counted from 0
};

struct DrawJournal {
  RobotProgram program;
  std::string program_sha256;
  std::size_t done_motions = 0;
  int finished_strokes = 0, strokes = 0;
  bool complete = false;
  DrawSession session;
};

// Original motions done, given the device's executed index: more than done_motions when the
// device kept its count (its index lies inside the session's frames), else done_motions.
std::size_t motions_done(const DrawJournal& journal, std::uint64_t executed_index);

std::string journal_to_json(const DrawJournal& journal);
// Throws Error naming `source` and the field.
DrawJournal parse_journal(const std::string& text, const std::string& source);

}  // namespace suiboku
