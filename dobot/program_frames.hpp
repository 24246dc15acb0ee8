// A RobotProgram as the queued frames the client streams (dobot/client.hpp), each with the motion
// it belongs to: strokes as runs of absolute CP commands (the controller blends them), travel,
// lifts, dips and scrapes as MOVL PTP moves — each preceded by SetPTPCoordinateParams when its
// speed differs from the one before (the first PTP speed is the calibration's travel speed, which
// the connect sequence sets) — and dwells as WAIT. Deterministic: a drawing's frames, and so the
// device index each gets, follow from the program alone.
#pragma once

#include <vector>

#include "core/planning/robot_program.hpp"
#include "core/robot/calibration.hpp"
#include "dobot/protocol.hpp"

namespace suiboku::dobot {

struct QueuedFrame {
  Frame frame;
  std::size_t motion = 0;
};

std::vector<QueuedFrame> queued_frames(const RobotProgram& program, const Calibration& calibration);

}  // namespace suiboku::dobot
