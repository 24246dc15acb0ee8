// The simulated Dobot's engine (no I/O: dobot-sim wraps it in a pseudo-terminal): it behaves like
// the device, not like Suiboku's client (docs/dobot-magician.md):
//   - every well-formed frame is answered exactly once, echoing ID and Ctrl; bad checksums are
//     dropped silently (FrameParser);
//   - queued sets get 64-bit indices (from 1) and go into a finite queue (default 32) that runs
//     only after StartExec; the reply to a queued set is its index; GetQueuedCmdCurrentIndex
//     returns the index of the last command finished;
//   - a full queue takes no more: the frame gets no ack and is dropped (the default), or is acked
//     (with the index it would have had) and dropped;
//   - GetQueuedCmdLeftSpace counts the command in progress as occupying its slot, so
//     executed index + (capacity − left space) is the last index taken, at any instant;
//   - unreachable targets latch alarm 0x11 and joint-limit violations 0x12 (the target is not
//     moved to) and stop the queue until ClearAllAlarmsState (ID 20 with rw, or ID 21);
//   - GetPose reports forward kinematics of the current joints with the tool bias, and r = J1 + J4
//     as the real arm does: a Cartesian PTP target's r sets the servo J4 = r − J1, a joint target
//     sets J4 itself, CP moves keep J4;
//   - parameter sets (home, tool offset, PTP, CP, ARC parameters) are stored as sent and read back
//     by the matching get; a set whose params are too short for its command changes nothing and is
//     counted (malformed_frames());
//   - GetDeviceTime is the milliseconds since power-on (simulated time);
//   - tolerated variants: a 14-byte SetCPCmd, an empty SetHOMECmd, clear alarms as ID 21;
//   - SetJOGCmd (73) is immediate, whatever its isQueued bit: cmd 1–8 moves axis A–D (X, Y, Z, R,
//     or J1–J4 with isJoint) + / − at the JOG coordinate (71) or joint (72) velocity × the JOG
//     common ratio (72) until cmd 0, while no queued motion runs; a jog that would leave the
//     workspace or the joint limits stops where it is (no alarm). Its moves are in the trace
//     (id 73, index 0), so a jog down onto the paper paints.
// Motions run in simulated time (advance()) with the trapezoidal model of core/robot/trapezoid.hpp:
// PTP moves at the PTP coordinate velocity × common ratio; consecutive CP commands in the queue
// blend into one run timed as one trapezoid over its length (the controller's look-ahead), at the
// CP command's velocity field when set, else the CP params' junction velocity. CP commands that
// arrive while a run is still before its deceleration join it (the profile up to there is the
// same for the longer run); a client that falls behind makes the arm slow down and stop, as a
// starved controller does.
//
// Inputs   receive: the client's bytes, in any split; advance / run_until_idle: simulated seconds;
//          SimOptions (queue capacity, full-queue mode, an alarm to inject, joint limits, start)
// Outputs  receive: the reply bytes (whole frames; empty when nothing is answered); the state:
//          indices, alarms, tool position (firmware frame, mm), the trace (mm, simulated s)
// Errors   receive never throws (bad frames are dropped or counted); advance / run_until_idle
//          throw Error (core/robot/trapezoid.hpp) when a move starts at a speed or acceleration ≤ 0
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <map>
#include <span>
#include <vector>

#include "core/robot/kinematics.hpp"
#include "dobot/protocol.hpp"

namespace suiboku::dobot {

enum class QueueFullMode : std::uint8_t { NoAck, AckAndDrop };

struct SimOptions {
  std::size_t queue_capacity = 32;
  QueueFullMode when_full = QueueFullMode::NoAck;
  // A fault to inject: once this many queued commands have finished, latch `inject_alarm_code`.
  std::uint64_t inject_alarm_after = 0;  // 0: never
  int inject_alarm_code = 0x50;          // lost step on joint 1
  JointLimits limits;
  Joints start{0.0, 30.0, 30.0};
};

struct ExecutedCommand {
  std::uint64_t index = 0;
  std::uint8_t id = 0;
  double start_s = 0.0, end_s = 0.0;
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  bool moved = false;        // a motion that reached its target
  bool interrupted = false;  // a motion force-stopped on the way (`to` is where it stopped)
  int alarm = -1;            // the alarm it latched instead, if any
};

class SimulatedDobot {
 public:
  explicit SimulatedDobot(const SimOptions& options = {});

  // Bytes from the client; returns the reply bytes (empty when nothing is to be answered).
  std::vector<std::uint8_t> receive(std::span<const std::uint8_t> bytes);
  // Runs the queue for `seconds` of simulated time.
  void advance(double seconds);
  // Runs until the queue is empty or stopped (at most `limit_s`); returns the time taken.
  double run_until_idle(double limit_s = 1e6);

  double time() const { return now_; }
  std::uint64_t executed_index() const { return executed_; }
  std::uint64_t taken_index() const { return next_index_ - 1; }  // last index given out
  std::size_t queued() const { return queue_.size(); }
  const std::vector<int>& alarms() const { return alarms_; }
  const std::vector<ExecutedCommand>& trace() const { return trace_; }
  Eigen::Vector3d position() const;  // tool position (firmware frame, tool bias included)
  double j4() const { return j4_; }  // the servo, degrees; r = J1 + J4
  const ArmGeometry& arm() const { return arm_; }
  // Frames well-formed by the checksum whose params were too short for their command.
  std::uint64_t malformed_frames() const { return malformed_; }

 private:
  struct Queued {
    std::uint64_t index;
    Frame frame;
  };
  std::vector<std::uint8_t> answer(const Frame& f);
  std::vector<std::uint8_t> answer_queued(const Frame& f);
  void answer_immediate_set(const Frame& f);
  std::vector<std::uint8_t> answer_get(const Frame& f);
  void store_setting(const Frame& f);
  float setting(std::uint8_t id, int k) const;
  void force_stop();
  void start_next();
  bool start_wait(const Queued& q);
  void start_motion(const Queued& q, const Eigen::Vector3d& target, double j4);
  void start_cp_run(const Frame& f, const Eigen::Vector3d& from, const Eigen::Vector3d& target);
  void finish_current();
  void maybe_inject_alarm();
  std::size_t queued_or_running() const { return queue_.size() + (current_.active ? 1 : 0); }
  // The target of a motion command and the servo angle J4 it ends with; false for commands that do
  // not move (or are too short to say where to).
  bool target_of(const Frame& f, Eigen::Vector3d& target, double* j4 = nullptr) const;

  SimOptions options_;
  FrameParser parser_;
  ArmGeometry arm_;
  Joints joints_;
  double j4_ = 0.0;
  std::deque<Queued> queue_;
  std::uint64_t next_index_ = 1, executed_ = 0;
  bool executing_ = false, injected_ = false;
  std::vector<int> alarms_;
  double now_ = 0.0;
  std::uint64_t malformed_ = 0;
  // Parameter sets by command ID, their params as the client sent them (or the power-on values).
  std::map<std::uint8_t, std::vector<std::uint8_t>> settings_;
  // The motion in progress: a straight move, or one CP segment of a blended run.
  struct Current {
    bool active = false;
    Queued command;
    Eigen::Vector3d from, to;
    double start_s = 0.0, end_s = 0.0;
    double j4 = 0.0;  // the servo angle at the end
  } current_;
  // The blended CP run the current segment belongs to.
  struct Run {
    double start_s = 0.0, length = 0.0, done = 0.0, speed = 0.0, accel = 0.0;
    int left = 0;                                   // segments still to start
    Eigen::Vector3d end = Eigen::Vector3d::Zero();  // target of the last segment counted
  } run_;
  void extend_run();
  // The jog in progress (SetJOGCmd): axis 0–3 (X, Y, Z, R or J1–J4), direction ±1.
  struct Jog {
    bool active = false, joint = false;
    int axis = 0, sign = 0;
  } jog_;
  void start_jog(const Frame& f);
  void jog_until(double until);
  bool jog_step(double dt);
  std::vector<ExecutedCommand> trace_;
};

}  // namespace suiboku::dobot
