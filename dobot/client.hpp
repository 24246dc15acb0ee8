// The Dobot client (no Qt): requests matched to replies by ID with a per-request timeout; the
// connect sequence (the device answers, alarms cleared, queue force-stopped and cleared, its
// capacity read, tool offset and speeds set, queue started), optional homing; and streaming of a
// RobotProgram as queued frames (dobot/program_frames.hpp) with flow control — at most
// max_in_flight commands taken and not yet executed (last taken index − GetQueuedCmdCurrentIndex,
// polled every poll_ms), never above the queue's capacity.
//
// No loss, no duplicates (docs/dobot-magician.md): the link may drop, corrupt or
// delay bytes, so
//   - after a timeout the client resynchronises: it sends a marker request (cycling through four
//     harmless gets with distinct IDs) and discards everything until the marker's reply — the
//     controller answers in order, so every late reply is behind it;
//   - a queued command whose ack did not come is never blindly resent: the device's last taken
//     index, executed index + capacity − left space (read as index, space, index until the two
//     indexes agree), says whether it was taken (the ack was lost: it is counted, not resent) or
//     not (it is sent again); a reply to a queued command is accepted only with the next index;
//   - a latched alarm stops the drawing with the alarm's name.
// Pause stops sending at the next stroke end and waits for the arm; emergency stop force-stops and
// clears the queue at once. Both are flags, safe to set from another thread or a signal handler.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "core/robot/calibration.hpp"
#include "core/robot/robot_program.hpp"
#include "dobot/program_frames.hpp"
#include "dobot/protocol.hpp"
#include "dobot/transport.hpp"

namespace suiboku::dobot {

struct ClientOptions {
  int reply_timeout_ms = 1000;
  int max_in_flight = 16;
  int poll_ms = 10;       // GetQueuedCmdCurrentIndex at most this often (100 Hz)
  int max_attempts = 12;  // consecutive failed exchanges before the link counts as dead
  double stall_s = 60.0;  // no progress this long with commands in flight is an error
};

struct DrawProgress {
  std::size_t motions_done = 0, motions = 0;
  int strokes_done = 0, strokes = 0;
  double estimated_left_s = 0.0;
};

struct LinkStats {
  std::uint64_t timeouts = 0, lost_acks = 0, resent = 0, stale_replies = 0;
};

struct DrawListener {
  // Before the first frame: the device's last taken index, and each motion's last frame.
  std::function<void(std::uint64_t base_index, const std::vector<std::uint64_t>& last_frame)>
      started;
  // The motions [0, done) of the program have been executed and motion done − 1 ends a stroke.
  std::function<void(std::size_t done)> stroke_finished;
  std::function<void(const DrawProgress&)> progress;
};

enum class DrawOutcome { Finished, Paused, Stopped };

class DobotClient {
 public:
  explicit DobotClient(Link& link, const ClientOptions& options = {});
  // An immediate request (idempotent: retried after a resync); throws Error when the device
  // stays silent.
  Frame request(const Frame& frame);
  // Fresh start: alarms cleared, queue stopped and cleared, parameters set, queue started.
  void connect(const Calibration& calibration);
  // Optional homing after connect: the home position set to `at` (the program's first point, at
  // the safe plane), SetHOMECmd queued, and waits until the arm is there.
  void home(const Eigen::Vector3d& at);
  // Waits until the device has executed everything it took (or an alarm stopped it), for a
  // resume; throws Error after `max_s` without progress.
  void wait_until_idle(double max_s);
  std::uint64_t executed_index();
  std::uint64_t taken_index();  // executed + capacity − left space
  std::vector<int> alarms();
  Eigen::Vector3d position();
  // Streams the program and waits until the arm has executed it, or a pause / stop.
  DrawOutcome draw(const RobotProgram& program, const Calibration& calibration,
                   const DrawListener& listener = {});
  void request_pause() { pause_ = true; }
  void emergency_stop() { stop_ = true; }
  const LinkStats& stats() const { return stats_; }
  std::size_t capacity() const { return capacity_; }
  // The queue's capacity when it cannot be measured (a resume, before the queue is cleared).
  void set_capacity(std::size_t capacity) { capacity_ = capacity; }

 private:
  std::optional<Frame> exchange(const Frame& frame, const std::function<bool(const Frame&)>& ok);
  void resync();
  void sync_index();
  std::uint64_t send_queued(const Frame& frame);
  void poll(const std::function<void()>& on_progress);
  void throw_if_alarm(const std::string& when);
  void force_stop();
  Link& link_;
  ClientOptions options_;
  FrameParser parser_;
  std::uint64_t last_index_ = 0, executed_ = 0;
  std::size_t capacity_ = 32;
  unsigned marker_ = 0;
  LinkStats stats_;
  std::atomic<bool> pause_{false}, stop_{false};
};

}  // namespace suiboku::dobot
