// The Dobot Magician serial protocol (docs/dobot-magician.md): frames
//   AA AA | Len | ID | Ctrl | Params (Len − 2 bytes) | Checksum
// with Ctrl bit 0 = rw (1 write) and bit 1 = isQueued, little-endian packed params, and the
// checksum the two's complement of the 8-bit sum of ID, Ctrl and the params. Len < 0xAA.
//
// A FrameParser takes bytes as they arrive, in any split, and yields whole frames; it resyncs
// like the official DLL (a byte that is not AA is dropped; AA followed by not-AA drops both; a
// Len ≥ 0xAA drops one byte; a bad checksum drops three), never reads past what it was given, and
// counts what it dropped. No Qt, no I/O.
//
// Inputs   Frames (ID, Ctrl, at most 167 param bytes); request fields as floats in mm, °, mm/s,
//          mm/s², % or ms; FrameParser::feed: the wire's bytes, in any split
// Outputs  encode: the frame's wire bytes; FrameParser::next: the next whole Frame; decode_*: a
//          Pose (mm, °), a queue index, the left space or the latched alarm codes
// Errors   Error from encode when the params do not fit, and from Reader and decode_* on a reply
//          too short or of another command; FrameParser never throws (it drops and counts)
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace suiboku::dobot {

inline constexpr std::uint8_t kSync = 0xAA;
inline constexpr std::size_t kMaxLen = 0xA9;  // Len < 0xAA: at most 167 param bytes

enum Ctrl : std::uint8_t { kGet = 0x00, kSet = 0x01, kQueuedSet = 0x03 };

struct Frame {
  std::uint8_t id = 0;
  std::uint8_t ctrl = 0;
  std::vector<std::uint8_t> params;
  bool rw() const { return ctrl & 0x01; }
  bool queued() const { return ctrl & 0x02; }
  bool operator==(const Frame&) const = default;
};

std::uint8_t checksum(std::uint8_t id, std::uint8_t ctrl, std::span<const std::uint8_t> params);
// Throws Error when the params do not fit a frame.
std::vector<std::uint8_t> encode(const Frame& frame);

class FrameParser {
 public:
  void feed(std::span<const std::uint8_t> bytes);
  // The next whole frame, if one has arrived.
  std::optional<Frame> next();
  std::size_t dropped_bytes() const { return dropped_; }
  std::size_t bad_checksums() const { return bad_checksums_; }
  std::size_t buffered() const { return buffer_.size(); }
  // Gives up on the frame at the head (a corrupted Len can make it wait for bytes that never
  // come): drops its first byte so next() looks for the next sync. For a reader that has waited
  // longer than any frame takes to arrive.
  void drop_partial();

 private:
  std::deque<std::uint8_t> buffer_;
  std::size_t dropped_ = 0, bad_checksums_ = 0;
};

// Little-endian packing of params.
class Params {
 public:
  Params& u8(std::uint8_t v);
  Params& u16(std::uint16_t v);
  Params& u32(std::uint32_t v);
  Params& u64(std::uint64_t v);
  Params& f32(float v);
  std::vector<std::uint8_t> bytes;
};

// Reads params in order; every read checks the length (throws Error when short).
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  std::uint8_t u8();
  std::uint16_t u16();
  std::uint32_t u32();
  std::uint64_t u64();
  float f32();
  std::size_t left() const { return bytes_.size() - at_; }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

// Command IDs the project sends and the simulator answers.
namespace id {
inline constexpr std::uint8_t kDeviceSN = 0, kDeviceName = 1, kDeviceVersion = 2, kDeviceTime = 4,
                              kPose = 10, kAlarms = 20, kClearAlarmsDoc = 21, kHomeParams = 30,
                              kHomeCmd = 31, kEndEffectorParams = 60, kJogJointParams = 70,
                              kJogCoordinateParams = 71, kJogCommonParams = 72, kJogCmd = 73,
                              kPtpJointParams = 80, kPtpCoordinateParams = 81, kPtpJumpParams = 82,
                              kPtpCommonParams = 83, kPtpCmd = 84, kCpParams = 90, kCpCmd = 91,
                              kArcParams = 100, kArcCmd = 101, kWaitCmd = 110, kQueueStart = 240,
                              kQueueStop = 241, kQueueForceStop = 242, kQueueClear = 245,
                              kQueueCurrentIndex = 246, kQueueLeftSpace = 247;
}  // namespace id

enum class PtpMode : std::uint8_t {
  JumpXyz = 0,
  MovjXyz = 1,
  MovlXyz = 2,
  JumpAngle = 3,
  MovjAngle = 4,
  MovlAngle = 5,
  MovjInc = 6,
  MovlInc = 7,
  MovjXyzInc = 8,
  JumpMovlXyz = 9
};

struct Pose {
  float x = 0, y = 0, z = 0, r = 0;
  float j1 = 0, j2 = 0, j3 = 0, j4 = 0;
};

// Requests.
Frame get_device_version();
Frame get_pose();
Frame get_alarms();
Frame clear_alarms();  // ID 20 with rw = 1, as hardware-tested clients send it
Frame set_home_params(float x, float y, float z, float r, bool queued);
Frame set_home_cmd();
Frame set_end_effector_params(float x_bias, float y_bias, float z_bias, bool queued);
Frame set_ptp_coordinate_params(float xyz_velocity, float r_velocity, float xyz_acceleration,
                                float r_acceleration, bool queued);
Frame set_ptp_common_params(float velocity_ratio, float acceleration_ratio, bool queued);
Frame set_ptp_cmd(PtpMode mode, float x, float y, float z, float r);
Frame set_cp_params(float plan_acc, float junction_vel, float acc, bool real_time, bool queued);
Frame set_cp_cmd(bool absolute, float x, float y, float z, float velocity);
Frame set_wait_cmd(std::uint32_t milliseconds);
// JOG (IDs 70–73): velocities and accelerations per axis (X, Y, Z, R or J1–J4), the common
// ratios in %, and the jog itself: cmd 0 stops, 1/2 axis A + / −, … 7/8 axis D + / − (immediate).
Frame set_jog_joint_params(const float velocity[4], const float acceleration[4], bool queued);
Frame set_jog_coordinate_params(const float velocity[4], const float acceleration[4], bool queued);
Frame set_jog_common_params(float velocity_ratio, float acceleration_ratio, bool queued);
Frame set_jog_cmd(bool joint, std::uint8_t cmd);
Frame queue_start();
Frame queue_stop();
Frame queue_force_stop();
Frame queue_clear();
Frame get_queue_current_index();
Frame get_queue_left_space();

// Replies. Each throws Error when the frame is not that reply (or is too short for it).
Pose decode_pose(const Frame& reply);
std::uint64_t decode_queued_index(const Frame& reply);  // reply to a queued set, or to 246
std::uint32_t decode_left_space(const Frame& reply);
std::vector<int> decode_alarms(const Frame& reply);  // the latched alarm codes, ascending
std::vector<std::uint8_t> encode_alarms(const std::vector<int>& codes);  // 16-byte bitmap

// "plan: inverse calc (unreachable)" for 0x11, …; "alarm 0xNN" for codes without a name here.
std::string alarm_name(int code);

}  // namespace suiboku::dobot
