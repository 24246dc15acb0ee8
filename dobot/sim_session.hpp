// A run of the simulated Dobot on a pseudo-terminal (what dobot-sim does): the engine
// (dobot/sim_engine.hpp) behind a faulty wire (dobot/sim_faults.hpp), its queue run in simulated
// time at `time_scale` × wall-clock, and, at the end, the JSON trace of every executed command
// and the paper the arm painted (dobot/sim_painter.hpp) written atomically, and a phone's photo
// of it.
//
// A disconnect after N queued commands is a pulled cable: the pseudo-terminal is closed (the
// client's port hangs up) while the arm goes on with its queue, and a new one opens at once — its
// path printed, `link` re-pointed to it — as a re-plugged cable: the device keeps its state, its
// indices and its paper.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "core/ink/phone_photo.hpp"
#include "core/robot/calibration.hpp"
#include "dobot/sim_engine.hpp"
#include "dobot/sim_faults.hpp"
#include "dobot/sim_painter.hpp"

namespace suiboku::dobot {

struct SimSessionOptions {
  SimOptions device;
  WireFaults wire;
  std::uint64_t disconnect_after = 0;  // queued commands taken; 0: never
  double time_scale = 1.0;
  std::string link;  // a symlink to the current pseudo-terminal
  Calibration calibration;
  std::optional<BrushTruth> brush;  // the arm's own truth; none: the calibration's
  SimPainterOptions painter;
  std::filesystem::path paper_png, trace_json;  // empty: not written
  float dpi = 150.0f;
  // The paper as a phone photographs it (core/ink/phone_photo.hpp), rendered at photo_dpi first.
  std::filesystem::path photo_jpg;
  PhonePhotoOptions photo;
  float photo_dpi = 300.0f;
  int photo_quality = 85;
  std::uint64_t seed = 1;  // paper texture and bristles
};

// Runs until `stop` is set; prints each pseudo-terminal's path (or the link) on `out`.
void run_sim_session(const SimSessionOptions& options, const std::atomic<bool>& stop,
                     std::ostream& out);

// The paper (paper_png) and its photo (photo_jpg) the executed commands painted, those asked for.
void write_paper(const SimSessionOptions& options, const std::vector<ExecutedCommand>& trace);
// The trace as JSON ("dobot_sim_trace": 1).
std::string trace_to_json(const std::vector<ExecutedCommand>& trace);
// The brush strokes the executed commands painted, in paper millimetres
// (core/planning/robot_paper.hpp).
std::vector<BrushStroke> paint_trace(const std::vector<ExecutedCommand>& trace,
                                     const Calibration& calibration,
                                     const SimPainterOptions& options = {});
std::vector<BrushStroke> paint_trace(const std::vector<ExecutedCommand>& trace,
                                     const Calibration& calibration, const BrushTruth& truth,
                                     const SimPainterOptions& options = {});

}  // namespace suiboku::dobot
