// The Dobot client (no Qt): requests matched to replies by ID with a per-request timeout; the
// connect sequence (the device answers like a Magician, alarms cleared, queue force-stopped and
// cleared, its capacity read, tool offset and speeds set and read back, queue started), optional
// homing; and streaming of a RobotProgram as queued frames (dobot/program_frames.hpp) with flow
// control — at most max_in_flight commands taken and not yet executed (last taken index − the
// verified executed index, polled every poll_ms), never above the queue's capacity.
//
// A link that never lies (docs/dobot-protocol.md): the wire may drop, corrupt or delay bytes, and
// the protocol's 8-bit checksum lets some damage through, so
//   - after a timeout the client resynchronises: padding that cannot complete a damaged frame into
//     a valid one (dobot/resync_padding.hpp), then a marker request (one of four harmless gets with
//     distinct IDs); everything before the marker's reply is discarded;
//   - every immediate parameter set is read back and sent again until the device holds it;
//   - every reply is checked before it is believed: its size, indices never behind the verified
//     executed index nor beyond the last one taken, queue space within capacity, poses within the
//     Magician's reach, alarms confirmed by a second read; an implausible reply is a link fault;
//   - the executed index is *verified*: the lesser of two successive plausible reads, so one
//     forged reply can never advance it — progress, the journal and the end of a drawing rest on
//     it;
//   - a queued command whose ack did not come is never blindly resent: the device's last taken
//     index (executed + capacity − left space, read twice alike) says whether it was taken;
//   - a queue that stops advancing for far longer than the motion in progress takes is stuck
//     (DrawFailure::Stuck); a latched alarm stops the drawing with the alarm's name.
// Pause stops sending at the next stroke end and waits for the arm; emergency stop force-stops and
// clears the queue at once; both work in every wait (connect, homing, a resume's wait). Both are
// flags, safe to set from another thread or a signal handler.
//
// Inputs   a Link (the serial port's bytes), ClientOptions (ms, s); a Calibration and the
//          RobotProgram to draw (robot mm, mm/s); move_to and home targets in robot mm
// Outputs  draw: DrawOutcome (Finished, Paused, Stopped), progress through the DrawListener;
//          connect / home / move_to / wait_until_idle: false when paused or stopped; Pose (mm, °)
// Errors   Error when the link is lost, the device falls silent, refuses, alarms or its queue is
//          stuck; failure() then says which (DrawFailure)
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "core/planning/robot_program.hpp"
#include "core/robot/calibration.hpp"
#include "dobot/program_frames.hpp"
#include "dobot/protocol.hpp"
#include "dobot/transport.hpp"

namespace suiboku::dobot {

struct ClientOptions {
  int reply_timeout_ms = 1000;
  int max_in_flight = 16;
  int poll_ms = 10;         // GetQueuedCmdCurrentIndex at most this often (100 Hz)
  int max_attempts = 12;    // consecutive failed exchanges before the link counts as dead
  double stall_s = 10.0;    // a queue still this long past twice its motion's time is stuck
  double identify_s = 4.0;  // a port that does not answer like a Magician by then is refused
};

struct DrawProgress {
  std::size_t motions_done = 0, motions = 0;
  int strokes_done = 0, strokes = 0;
  double estimated_left_s = 0.0;
};

struct LinkStats {
  std::uint64_t timeouts = 0, lost_acks = 0, resent = 0, stale_replies = 0, implausible = 0,
                readback_mismatches = 0;
};

// What made the last Error of a client: the port went away (resume once it is back), the device
// stopped answering on an open port or its queue is stuck (both recoverable at once), an alarm,
// or the device refusing the drawing (not a Magician, parameters it does not keep, …).
enum class DrawFailure { None, LinkLost, Silent, Alarm, Stuck, Refused };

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
  // Fresh start: the device identified, alarms cleared, queue stopped and cleared, parameters set
  // and verified, queue started. Throws Error "PORT is not a Dobot Magician" within identify_s for
  // a device that echoes or speaks another protocol. Returns false when paused or stopped.
  bool connect(const Calibration& calibration);
  // Optional homing after connect: the home position set to `at` (the program's first point, at
  // the safe plane), SetHOMECmd queued, and waits until the arm is there (false: interrupted).
  bool home(const Eigen::Vector3d& at);
  // Jogging (probing): a straight move to `target` (a queued PTP MOVL, r kept) waited
  // for (false: interrupted); a continuous jog (SetJOGCmd: 0 stops, 1/2 X + / −, 3/4 Y, 5/6 Z,
  // 7/8 R; joint: J1–J4) that runs until the next jog(…, 0); the full pose.
  bool move_to(const Eigen::Vector3d& target);
  void jog(bool joint, std::uint8_t cmd);
  Pose pose();
  // Waits until the device has executed everything it took (or an alarm stopped it), for a
  // resume; throws Error after `max_s` without progress; false when paused or stopped meanwhile.
  bool wait_until_idle(double max_s);
  // The verified executed index (two successive reads).
  std::uint64_t executed_index();
  std::uint64_t taken_index();  // executed + capacity − left space, read twice alike
  // Milliseconds since the device powered on (GetDeviceTime): a restarted arm counts from 0.
  std::uint32_t device_time_ms();
  std::vector<int> alarms();  // confirmed by a second read
  Eigen::Vector3d position();
  // Force-stops and clears the queue (an emergency stop, or recovering a stuck one).
  void force_stop();
  // Streams the program and waits until the arm has executed it, or a pause / stop.
  DrawOutcome draw(const RobotProgram& program, const Calibration& calibration,
                   const DrawListener& listener = {});
  void request_pause() { pause_ = true; }
  void emergency_stop() { stop_ = true; }
  bool interrupted() const { return pause_ || stop_; }
  bool stop_requested() const { return stop_; }
  const LinkStats& stats() const { return stats_; }
  DrawFailure failure() const { return failure_; }
  std::size_t capacity() const { return capacity_; }
  // The queue's capacity when it cannot be measured (a resume, before the queue is cleared).
  void set_capacity(std::size_t capacity) { capacity_ = capacity; }
  // The highest index the device can have given out (a resume knows it from the journal).
  void set_index_bound(std::uint64_t bound) { bound_ = bound; }

 private:
  struct Streaming;
  std::optional<Frame> exchange(const Frame& frame, const std::function<bool(const Frame&)>& ok);
  std::optional<Frame> take_reply(const Frame& frame, const std::function<bool(const Frame&)>& ok,
                                  bool& implausible);
  void write(const std::vector<std::uint8_t>& bytes);
  void resync();
  Frame identify();
  void set_verified(const Frame& set);
  bool believable(const Frame& reply);
  std::uint64_t read_index();
  std::uint64_t settled_index();
  std::optional<std::uint64_t> read_taken();
  std::uint64_t taken_after_lost_ack(std::uint64_t expected);
  bool sync_index();
  std::uint64_t send_queued(const Frame& frame);
  bool wait_for(std::uint64_t index, double max_s, const std::string& when);
  void throw_if_alarm(const std::string& when);
  [[noreturn]] void fail(DrawFailure kind, const std::string& message);
  bool wait_poll(Streaming& s, const char* when);
  std::optional<DrawOutcome> stream(Streaming& s);
  Link& link_;
  ClientOptions options_;
  FrameParser parser_;
  std::vector<std::uint8_t> last_sent_;  // the bytes since the device last answered
  std::uint64_t last_index_ = 0, executed_ = 0;
  std::optional<std::uint64_t> bound_, previous_read_;
  std::size_t capacity_ = 32;
  unsigned marker_ = 0;
  LinkStats stats_;
  DrawFailure failure_ = DrawFailure::None;
  std::atomic<bool> pause_{false}, stop_{false};
};

}  // namespace suiboku::dobot
