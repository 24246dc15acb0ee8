#include "dobot/protocol.hpp"

#include <bit>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "core/base/error.hpp"

namespace suiboku::dobot {

std::uint8_t checksum(std::uint8_t id, std::uint8_t ctrl, std::span<const std::uint8_t> params) {
  unsigned sum = id + ctrl;
  for (const std::uint8_t b : params) sum += b;
  return static_cast<std::uint8_t>((0x100 - (sum & 0xFF)) & 0xFF);
}

std::vector<std::uint8_t> encode(const Frame& f) {
  if (f.params.size() + 2 > kMaxLen)
    throw Error("a Dobot frame holds at most " + std::to_string(kMaxLen - 2) +
                " parameter bytes, not " + std::to_string(f.params.size()));
  std::vector<std::uint8_t> out;
  out.reserve(f.params.size() + 6);
  out.push_back(kSync);
  out.push_back(kSync);
  out.push_back(static_cast<std::uint8_t>(f.params.size() + 2));
  out.push_back(f.id);
  out.push_back(f.ctrl);
  for (const std::uint8_t b : f.params) out.push_back(b);
  out.push_back(checksum(f.id, f.ctrl, f.params));
  return out;
}

void FrameParser::feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void FrameParser::drop_partial() {
  if (buffer_.empty()) return;
  buffer_.pop_front();
  ++dropped_;
}

std::optional<Frame> FrameParser::next() {
  while (!buffer_.empty()) {
    if (buffer_[0] != kSync) {
      buffer_.pop_front();
      ++dropped_;
      continue;
    }
    if (buffer_.size() < 2) return std::nullopt;
    if (buffer_[1] != kSync) {
      buffer_.erase(buffer_.begin(), buffer_.begin() + 2);
      dropped_ += 2;
      continue;
    }
    if (buffer_.size() < 3) return std::nullopt;
    const std::size_t len = buffer_[2];
    if (len >= kSync || len < 2) {
      buffer_.pop_front();
      ++dropped_;
      continue;
    }
    if (buffer_.size() < 3 + len + 1) return std::nullopt;
    Frame f;
    f.id = buffer_[3];
    f.ctrl = buffer_[4];
    f.params.assign(buffer_.begin() + 5, buffer_.begin() + static_cast<std::ptrdiff_t>(3 + len));
    const std::uint8_t sum = buffer_[3 + len];
    if (checksum(f.id, f.ctrl, f.params) != sum) {
      buffer_.erase(buffer_.begin(), buffer_.begin() + 3);
      dropped_ += 3;
      ++bad_checksums_;
      continue;
    }
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(3 + len + 1));
    return f;
  }
  return std::nullopt;
}

Params& Params::u8(std::uint8_t v) {
  bytes.push_back(v);
  return *this;
}
Params& Params::u16(std::uint16_t v) {
  for (int i = 0; i < 2; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  return *this;
}
Params& Params::u32(std::uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  return *this;
}
Params& Params::u64(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  return *this;
}
Params& Params::f32(float v) {
  return u32(std::bit_cast<std::uint32_t>(v));
}

namespace {

Error short_params() {
  return Error("a Dobot frame's parameters are shorter than its command needs");
}

}  // namespace

std::uint8_t Reader::u8() {
  if (left() < 1) throw short_params();
  return bytes_[at_++];
}
std::uint16_t Reader::u16() {
  if (left() < 2) throw short_params();
  std::uint16_t v = 0;
  for (int i = 0; i < 2; ++i) v |= static_cast<std::uint16_t>(bytes_[at_++] << (8 * i));
  return v;
}
std::uint32_t Reader::u32() {
  if (left() < 4) throw short_params();
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(bytes_[at_++]) << (8 * i);
  return v;
}
std::uint64_t Reader::u64() {
  if (left() < 8) throw short_params();
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(bytes_[at_++]) << (8 * i);
  return v;
}
float Reader::f32() {
  return std::bit_cast<float>(u32());
}

namespace {

Frame make(std::uint8_t id, std::uint8_t ctrl, Params p = {}) {
  return {id, ctrl, std::move(p.bytes)};
}
std::uint8_t set_ctrl(bool queued) {
  return queued ? kQueuedSet : kSet;
}

void expect(const Frame& f, std::uint8_t id, const char* what) {
  if (f.id != id)
    throw Error(std::string("the Dobot sent a frame with ID ") + std::to_string(f.id) +
                " where a " + what + " reply was due");
}

}  // namespace

Frame get_device_version() {
  return make(id::kDeviceVersion, kGet);
}
Frame get_pose() {
  return make(id::kPose, kGet);
}
Frame get_alarms() {
  return make(id::kAlarms, kGet);
}
Frame clear_alarms() {
  return make(id::kAlarms, kSet);
}
Frame set_home_params(float x, float y, float z, float r, bool q) {
  return make(id::kHomeParams, set_ctrl(q), Params().f32(x).f32(y).f32(z).f32(r));
}
Frame set_home_cmd() {
  return make(id::kHomeCmd, kQueuedSet, Params().u32(0));
}
Frame set_end_effector_params(float x, float y, float z, bool q) {
  return make(id::kEndEffectorParams, set_ctrl(q), Params().f32(x).f32(y).f32(z));
}
Frame set_ptp_coordinate_params(float xv, float rv, float xa, float ra, bool q) {
  return make(id::kPtpCoordinateParams, set_ctrl(q), Params().f32(xv).f32(rv).f32(xa).f32(ra));
}
Frame set_ptp_common_params(float v, float a, bool q) {
  return make(id::kPtpCommonParams, set_ctrl(q), Params().f32(v).f32(a));
}
Frame set_ptp_cmd(PtpMode mode, float x, float y, float z, float r) {
  return make(id::kPtpCmd, kQueuedSet,
              Params().u8(static_cast<std::uint8_t>(mode)).f32(x).f32(y).f32(z).f32(r));
}
Frame set_cp_params(float plan_acc, float junction_vel, float acc, bool real_time, bool q) {
  return make(id::kCpParams, set_ctrl(q),
              Params().f32(plan_acc).f32(junction_vel).f32(acc).u8(real_time ? 1 : 0));
}
Frame set_cp_cmd(bool absolute, float x, float y, float z, float velocity) {
  return make(id::kCpCmd, kQueuedSet,
              Params().u8(absolute ? 1 : 0).f32(x).f32(y).f32(z).f32(velocity));
}
namespace {
Frame jog_axes(std::uint8_t id, const float velocity[4], const float acceleration[4], bool q) {
  Params p;
  for (int i = 0; i < 4; ++i) p.f32(velocity[i]);
  for (int i = 0; i < 4; ++i) p.f32(acceleration[i]);
  return make(id, set_ctrl(q), std::move(p));
}
}  // namespace
Frame set_jog_joint_params(const float velocity[4], const float acceleration[4], bool q) {
  return jog_axes(id::kJogJointParams, velocity, acceleration, q);
}
Frame set_jog_coordinate_params(const float velocity[4], const float acceleration[4], bool q) {
  return jog_axes(id::kJogCoordinateParams, velocity, acceleration, q);
}
Frame set_jog_common_params(float velocity_ratio, float acceleration_ratio, bool q) {
  return make(id::kJogCommonParams, set_ctrl(q),
              Params().f32(velocity_ratio).f32(acceleration_ratio));
}
Frame set_jog_cmd(bool joint, std::uint8_t cmd) {
  return make(id::kJogCmd, set_ctrl(false), Params().u8(joint ? 1 : 0).u8(cmd));
}
Frame set_wait_cmd(std::uint32_t ms) {
  return make(id::kWaitCmd, kQueuedSet, Params().u32(ms));
}
Frame queue_start() {
  return make(id::kQueueStart, kSet);
}
Frame queue_stop() {
  return make(id::kQueueStop, kSet);
}
Frame queue_force_stop() {
  return make(id::kQueueForceStop, kSet);
}
Frame queue_clear() {
  return make(id::kQueueClear, kSet);
}
Frame get_queue_current_index() {
  return make(id::kQueueCurrentIndex, kGet);
}
Frame get_queue_left_space() {
  return make(id::kQueueLeftSpace, kGet);
}

Pose decode_pose(const Frame& f) {
  expect(f, id::kPose, "GetPose");
  Reader r(f.params);
  Pose p;
  p.x = r.f32(), p.y = r.f32(), p.z = r.f32(), p.r = r.f32();
  p.j1 = r.f32(), p.j2 = r.f32(), p.j3 = r.f32(), p.j4 = r.f32();
  return p;
}

std::uint64_t decode_queued_index(const Frame& f) {
  if (!(f.queued() || f.id == id::kQueueCurrentIndex))
    throw Error("the Dobot sent a frame with ID " + std::to_string(f.id) +
                " where a queued-command or current-index reply was due");
  Reader r(f.params);
  return r.u64();
}

std::uint32_t decode_left_space(const Frame& f) {
  expect(f, id::kQueueLeftSpace, "GetQueuedCmdLeftSpace");
  Reader r(f.params);
  return r.u32();
}

std::vector<int> decode_alarms(const Frame& f) {
  expect(f, id::kAlarms, "GetAlarmsState");
  std::vector<int> codes;
  for (std::size_t i = 0; i < f.params.size(); ++i)
    for (int j = 0; j < 8; ++j)
      if ((f.params[i] >> j) & 1) codes.push_back(static_cast<int>(8 * i) + j);
  return codes;
}

std::vector<std::uint8_t> encode_alarms(const std::vector<int>& codes) {
  std::vector<std::uint8_t> map(16, 0);
  for (const int c : codes)
    if (c >= 0 && c < 128)
      map[static_cast<std::size_t>(c / 8)] |= static_cast<std::uint8_t>(1 << (c % 8));
  return map;
}

std::string alarm_name(int code) {
  switch (code) {
    case 0x00:
      return "common: resetting";
    case 0x01:
      return "common: undefined instruction";
    case 0x02:
      return "common: file system";
    case 0x03:
      return "common: MCU-FPGA communication";
    case 0x04:
      return "common: angle sensor";
    case 0x10:
      return "plan: inverse singularity";
    case 0x11:
      return "plan: inverse calc (unreachable)";
    case 0x12:
      return "plan: inverse limit (joint limit)";
    case 0x13:
      return "plan: push data repeat";
    case 0x14:
      return "plan: arc input parameter";
    case 0x15:
      return "plan: jump parameter";
    case 0x16:
      return "plan: line hand";
    case 0x17:
      return "plan: line out of space";
    case 0x18:
      return "plan: arc out of space";
    case 0x19:
      return "plan: motion type";
    case 0x1A:
      return "plan: speed input parameter";
    case 0x1B:
      return "plan: CP calc";
    case 0x20:
      return "move: inverse singularity";
    case 0x21:
      return "move: inverse calc";
    case 0x22:
      return "move: inverse limit";
    case 0x48:
      return "limit: axis 2+3 (parallelogram) +";
    case 0x49:
      return "limit: axis 2+3 (parallelogram) -";
    default:
      break;
  }
  std::ostringstream s;
  if (code >= 0x30 && code <= 0x33) return "overspeed: axis " + std::to_string(code - 0x30 + 1);
  if (code >= 0x40 && code <= 0x47)
    return "limit: axis " + std::to_string((code - 0x40) / 2 + 1) + ((code % 2) ? " -" : " +");
  if (code >= 0x50 && code <= 0x53) return "lose step: axis " + std::to_string(code - 0x50 + 1);
  s << "alarm 0x" << std::hex << std::uppercase << std::setw(2) << std::setfill('0') << code;
  return s.str();
}

}  // namespace suiboku::dobot
