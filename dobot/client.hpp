// The Dobot client (no Qt): requests matched to replies by ID with a per-request timeout; the
// connect sequence (the device answers, alarms cleared, tool offset and speeds set, queue cleared
// and started); and streaming of a RobotProgram (core/robot_program.hpp) with flow control —
// at most max_in_flight queued commands ahead of the executed index (GetQueuedCmdCurrentIndex,
// polled every poll_ms), never above the controller's 32 — strokes as runs of absolute CP
// commands (the controller blends them), travel, lifts, dips and scrapes as MOVL PTP moves, dwells
// as WAIT. A latched alarm stops the drawing with the alarm's name.
//
// Not yet: reconciling lost or late acks, the journal and resume, pause / e-stop.
#pragma once

#include <functional>
#include <string>

#include "core/calibration.hpp"
#include "core/robot_program.hpp"
#include "dobot/protocol.hpp"
#include "dobot/transport.hpp"

namespace suiboku::dobot {

struct ClientOptions {
  int reply_timeout_ms = 1000;
  int max_in_flight = 16;
  int poll_ms = 2;
};

struct DrawProgress {
  std::size_t motion = 0, motions = 0;
  std::uint64_t stroke = 0;
  double estimated_left_s = 0.0;
};

class DobotClient {
 public:
  explicit DobotClient(Link& link, const ClientOptions& options = {});
  // Sends and waits for the reply with the same ID; throws Error on timeout.
  Frame request(const Frame& frame);
  void connect(const Calibration& calibration);
  std::uint64_t executed_index();
  std::vector<int> alarms();
  // Streams the whole program and waits until the arm has executed it.
  void draw(const RobotProgram& program, const Calibration& calibration,
            const std::function<void(const DrawProgress&)>& progress = {});

 private:
  std::uint64_t send_queued(const Frame& frame);
  void wait_for_room(std::size_t room);
  void throw_if_alarm(const std::string& when);
  Link& link_;
  ClientOptions options_;
  FrameParser parser_;
  std::uint64_t last_index_ = 0, executed_ = 0;
  double ptp_speed_ = -1.0;
};

}  // namespace suiboku::dobot
