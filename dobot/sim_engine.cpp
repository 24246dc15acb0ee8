#include "dobot/sim_engine.hpp"

#include <algorithm>
#include <cmath>

#include "core/robot/trapezoid.hpp"

namespace suiboku::dobot {
namespace {

// Time into a trapezoidal move at which `s` of its distance is covered (bisection on the
// monotone position law).
double time_at(const TrapezoidProfile& p, double s) {
  double lo = 0.0, hi = p.duration();
  if (s <= 0.0) return 0.0;
  if (s >= p.distance) return hi;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (p.position(mid) < s ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Frame reply(const Frame& f, Params p = {}) {
  return {f.id, f.ctrl, std::move(p.bytes)};
}

bool is_cp(const Frame& f) {
  return f.id == id::kCpCmd;
}

float f32_at(const std::vector<std::uint8_t>& bytes, std::size_t offset) {
  return Reader(std::span(bytes).subspan(offset, 4)).f32();
}

Eigen::Vector3d xyz_at(const std::vector<std::uint8_t>& bytes, std::size_t offset) {
  return {f32_at(bytes, offset), f32_at(bytes, offset + 4), f32_at(bytes, offset + 8)};
}

// The parameter sets the device stores, with their params' size and power-on values.
struct Setting {
  std::uint8_t id;
  std::vector<float> defaults;
  std::size_t extra_bytes = 0;  // trailing u8 flags after the floats
};
const std::vector<Setting>& settings_table() {
  static const std::vector<Setting> table = {
      {id::kHomeParams, {200, 0, 0, 0}},
      {id::kEndEffectorParams, {0, 0, 0}},
      {id::kJogJointParams, {15, 15, 15, 30, 50, 50, 50, 50}},
      {id::kJogCoordinateParams, {15, 15, 15, 30, 50, 50, 50, 50}},
      {id::kJogCommonParams, {100, 100}},
      {id::kPtpJointParams, {200, 200, 200, 200, 200, 200, 200, 200}},
      {id::kPtpCoordinateParams, {100, 100, 100, 100}},
      {id::kPtpJumpParams, {10, 200}},
      {id::kPtpCommonParams, {100, 100}},
      {id::kCpParams, {100, 50, 100}, 1},
      {id::kArcParams, {100, 100, 100, 100}},
  };
  return table;
}
const Setting* setting_of(std::uint8_t id) {
  for (const Setting& s : settings_table())
    if (s.id == id) return &s;
  return nullptr;
}
std::size_t size_of(const Setting& s) {
  return 4 * s.defaults.size() + s.extra_bytes;
}

}  // namespace

SimulatedDobot::SimulatedDobot(const SimOptions& options)
    : options_(options), joints_(options.start) {
  for (const Setting& s : settings_table()) {
    Params p;
    for (const float v : s.defaults) p.f32(v);
    p.bytes.resize(size_of(s), 0);
    settings_[s.id] = p.bytes;
  }
}

Eigen::Vector3d SimulatedDobot::position() const {
  return forward_kinematics(joints_, arm_);
}

std::vector<std::uint8_t> SimulatedDobot::receive(std::span<const std::uint8_t> bytes) {
  parser_.feed(bytes);
  std::vector<std::uint8_t> out;
  while (auto f = parser_.next()) {
    const auto r = answer(*f);
    out.insert(out.end(), r.begin(), r.end());
  }
  return out;
}

std::vector<std::uint8_t> SimulatedDobot::answer(const Frame& f) {
  if (f.id == id::kJogCmd && f.rw()) {
    start_jog(f);
    return encode(reply(f));
  }
  if (f.rw() && f.queued()) return answer_queued(f);
  if (!f.rw()) return answer_get(f);
  answer_immediate_set(f);
  return encode(reply(f));
}

std::vector<std::uint8_t> SimulatedDobot::answer_queued(const Frame& f) {
  if (queued_or_running() >= options_.queue_capacity) {
    if (options_.when_full == QueueFullMode::NoAck) return {};
    return encode(reply(f, Params().u64(next_index_)));  // acked, yet dropped
  }
  const std::uint64_t index = next_index_++;
  queue_.push_back({index, f});
  return encode(reply(f, Params().u64(index)));
}

void SimulatedDobot::store_setting(const Frame& f) {
  const Setting* s = setting_of(f.id);
  if (!s) return;
  if (f.params.size() < size_of(*s)) {
    ++malformed_;  // too short to say what to set: nothing changes
    return;
  }
  settings_[f.id].assign(f.params.begin(), f.params.begin() + static_cast<long>(size_of(*s)));
  if (f.id == id::kEndEffectorParams) {
    arm_.tool_x_mm = setting(f.id, 0);
    arm_.tool_z_mm = setting(f.id, 2);
  }
}

float SimulatedDobot::setting(std::uint8_t id, int k) const {
  return f32_at(settings_.at(id), 4 * static_cast<std::size_t>(k));
}

void SimulatedDobot::force_stop() {
  executing_ = false;
  if (!current_.active) return;
  // Stop where the brush is now; the command does not count as finished.
  const double u =
      current_.end_s > current_.start_s
          ? std::clamp((now_ - current_.start_s) / (current_.end_s - current_.start_s), 0.0, 1.0)
          : 1.0;
  const Eigen::Vector3d at = current_.from + u * (current_.to - current_.from);
  if (const auto ik = inverse_kinematics(at, arm_, options_.limits); ik.joints)
    joints_ = *ik.joints;
  ExecutedCommand rec;
  rec.index = current_.command.index;
  rec.id = current_.command.frame.id;
  rec.start_s = current_.start_s;
  rec.end_s = now_;
  rec.from = current_.from;
  rec.to = at;
  rec.interrupted = true;
  trace_.push_back(rec);
  current_.active = false;
  run_ = {};
}

void SimulatedDobot::answer_immediate_set(const Frame& f) {
  switch (f.id) {
    case id::kAlarms:
    case id::kClearAlarmsDoc:
      alarms_.clear();
      break;
    case id::kQueueStart:
      executing_ = true;
      break;
    case id::kQueueStop:
      executing_ = false;  // the command in progress finishes
      break;
    case id::kQueueForceStop:
      force_stop();
      break;
    case id::kQueueClear:
      queue_.clear();
      run_ = {};
      break;
    default:
      store_setting(f);
      break;
  }
}

std::vector<std::uint8_t> SimulatedDobot::answer_get(const Frame& f) {
  switch (f.id) {
    case id::kDeviceVersion:
      return encode(reply(f, Params().u8(3).u8(1).u8(2)));
    case id::kDeviceTime:
      return encode(reply(f, Params().u32(static_cast<std::uint32_t>(now_ * 1000.0))));
    case id::kPose: {
      const Eigen::Vector3d p = position();
      const auto f32 = [](double v) { return static_cast<float>(v); };
      Params q;
      q.f32(f32(p.x())).f32(f32(p.y())).f32(f32(p.z())).f32(f32(joints_.j1 + j4_));
      q.f32(f32(joints_.j1)).f32(f32(joints_.j2)).f32(f32(joints_.j3)).f32(f32(j4_));
      return encode(reply(f, q));
    }
    case id::kAlarms: {
      Params q;
      for (const std::uint8_t b : encode_alarms(alarms_)) q.u8(b);
      return encode(reply(f, q));
    }
    case id::kQueueCurrentIndex:
      return encode(reply(f, Params().u64(executed_)));
    case id::kQueueLeftSpace:
      return encode(reply(f, Params().u32(static_cast<std::uint32_t>(options_.queue_capacity -
                                                                     queued_or_running()))));
    default:
      if (const auto it = settings_.find(f.id); it != settings_.end())
        return encode(Frame{f.id, f.ctrl, it->second});
      return encode(reply(f));
  }
}

bool SimulatedDobot::target_of(const Frame& f, Eigen::Vector3d& target, double* j4) const {
  const std::size_t n = f.params.size();
  double servo = j4_;
  if (f.id == id::kPtpCmd) {
    if (n < 17) return false;
    const auto mode = static_cast<PtpMode>(f.params[0]);
    const Eigen::Vector3d v = xyz_at(f.params, 1);
    const double r = f32_at(f.params, 13);
    switch (mode) {
      case PtpMode::MovlInc:
      case PtpMode::MovjXyzInc:
        target = position() + v;
        servo = j4_ + r;
        break;
      case PtpMode::JumpAngle:
      case PtpMode::MovjAngle:
      case PtpMode::MovlAngle:
        target = forward_kinematics({v.x(), v.y(), v.z()}, arm_);
        servo = r;
        break;
      case PtpMode::MovjInc:
        target =
            forward_kinematics({joints_.j1 + v.x(), joints_.j2 + v.y(), joints_.j3 + v.z()}, arm_);
        servo = j4_ + r;
        break;
      default:  // a Cartesian target: r is the tool's yaw in the base frame, r = J1 + J4
        target = v;
        servo = r - std::atan2(v.y(), v.x()) * 180.0 / M_PI;
        break;
    }
  } else if (f.id == id::kCpCmd) {
    if (n < 13) return false;
    const Eigen::Vector3d v = xyz_at(f.params, 1);  // the 14-byte variant stops after z
    target = f.params[0] != 0 ? v : position() + v;
  } else if (f.id == id::kHomeCmd) {
    target = {setting(id::kHomeParams, 0), setting(id::kHomeParams, 1),
              setting(id::kHomeParams, 2)};
    servo = setting(id::kHomeParams, 3) - std::atan2(target.y(), target.x()) * 180.0 / M_PI;
  } else if (f.id == id::kArcCmd) {
    if (n < 32) return false;
    target = xyz_at(f.params, 16);
  } else {
    return false;
  }
  if (j4) *j4 = servo;
  return true;
}

bool SimulatedDobot::start_wait(const Queued& q) {
  if (q.frame.id != id::kWaitCmd) return false;
  double ms = 0.0;
  if (q.frame.params.size() >= 4)
    ms = Reader(q.frame.params).u32();
  else
    ++malformed_;  // no duration: no wait
  const Eigen::Vector3d at = position();
  current_ = {true, q, at, at, now_, now_ + ms / 1000.0, j4_};
  return true;
}

void SimulatedDobot::start_cp_run(const Frame& f, const Eigen::Vector3d& from,
                                  const Eigen::Vector3d& target) {
  // A new blended run: this CP command and every CP command right behind it.
  run_ = {};
  run_.start_s = now_;
  run_.length = (target - from).norm();
  run_.left = 1;
  Eigen::Vector3d at = target, next;
  for (const Queued& behind : queue_) {
    if (!is_cp(behind.frame) || !target_of(behind.frame, next)) break;
    run_.length += (next - at).norm();
    at = next;
    ++run_.left;
  }
  run_.end = at;
  const float v = f.params.size() >= 17 ? f32_at(f.params, 13) : 0.0f;
  run_.speed = v > 0.0f ? v : setting(id::kCpParams, 1);
  run_.accel = setting(id::kCpParams, 0);
}

void SimulatedDobot::start_motion(const Queued& q, const Eigen::Vector3d& target, double j4) {
  const Eigen::Vector3d from = position();
  const double dist = (target - from).norm();
  if (is_cp(q.frame)) {
    if (run_.left == 0)
      start_cp_run(q.frame, from, target);
    else
      extend_run();
    const TrapezoidProfile p = trapezoid(run_.length, run_.speed, run_.accel);
    const double t0 = time_at(p, run_.done), t1 = time_at(p, run_.done + dist);
    current_ = {true, q, from, target, run_.start_s + t0, run_.start_s + t1, j4};
    run_.done += dist;
    --run_.left;
    return;
  }
  run_ = {};
  const double v = setting(id::kPtpCoordinateParams, 0) * setting(id::kPtpCommonParams, 0) / 100.0,
               a = setting(id::kPtpCoordinateParams, 2) * setting(id::kPtpCommonParams, 1) / 100.0;
  current_ = {true, q, from, target, now_, now_ + trapezoid(dist, v, a).duration(), j4};
}

void SimulatedDobot::start_next() {
  while (!current_.active && executing_ && alarms_.empty() && !queue_.empty()) {
    const Queued q = queue_.front();
    queue_.pop_front();
    if (start_wait(q)) return;
    ExecutedCommand rec;
    rec.index = q.index;
    rec.id = q.frame.id;
    rec.start_s = rec.end_s = now_;
    rec.from = rec.to = position();
    Eigen::Vector3d target;
    double j4 = j4_;
    if (!target_of(q.frame, target, &j4)) {
      // A queued set of parameters (or something without motion): applies at once.
      answer_immediate_set(q.frame);
      executed_ = q.index;
      trace_.push_back(rec);
      maybe_inject_alarm();
      continue;
    }
    const IkResult ik = inverse_kinematics(target, arm_, options_.limits);
    const bool servo_ok = std::abs(j4) <= 150.0;
    if (!ik.joints || !servo_ok) {
      const int code = !ik.joints && ik.problem.find("reach") != std::string::npos ? 0x11 : 0x12;
      alarms_.push_back(code);
      executing_ = false;
      rec.to = target;
      rec.alarm = code;
      trace_.push_back(rec);
      run_ = {};
      return;
    }
    start_motion(q, target, j4);
    return;
  }
}

void SimulatedDobot::extend_run() {
  const TrapezoidProfile p = trapezoid(run_.length, run_.speed, run_.accel);
  const double peak = p.peak_speed();
  // Only while the run has not begun to slow down: up to there a longer run's profile is the same.
  if (run_.done > run_.length - peak * peak / (2.0 * run_.accel) + 1e-9) return;
  // The popped segment is counted in run_.left; the next left − 1 queued commands are too.
  std::size_t skip = static_cast<std::size_t>(std::max(run_.left - 1, 0));
  Eigen::Vector3d next;
  for (std::size_t i = skip; i < queue_.size(); ++i) {
    const Frame& f = queue_[i].frame;
    if (!is_cp(f) || !target_of(f, next)) break;
    run_.length += (next - run_.end).norm();
    run_.end = next;
    ++run_.left;
  }
}

void SimulatedDobot::finish_current() {
  ExecutedCommand rec;
  rec.index = current_.command.index;
  rec.id = current_.command.frame.id;
  rec.start_s = current_.start_s;
  rec.end_s = current_.end_s;
  rec.from = current_.from;
  rec.to = current_.to;
  rec.moved = current_.command.frame.id != id::kWaitCmd;
  if (rec.moved) {
    if (const auto ik = inverse_kinematics(current_.to, arm_, options_.limits); ik.joints)
      joints_ = *ik.joints;
    j4_ = current_.j4;
  }
  executed_ = rec.index;
  trace_.push_back(rec);
  current_.active = false;
  maybe_inject_alarm();
}

void SimulatedDobot::maybe_inject_alarm() {
  if (!options_.inject_alarm_after || injected_ || executed_ < options_.inject_alarm_after) return;
  injected_ = true;
  alarms_.push_back(options_.inject_alarm_code);
  executing_ = false;
  run_ = {};
}

void SimulatedDobot::advance(double seconds) {
  const double until = now_ + seconds;
  while (true) {
    if (!current_.active) start_next();
    if (!current_.active) break;
    if (current_.end_s > until) break;
    now_ = std::max(now_, current_.end_s);
    finish_current();
  }
  if (jog_.active && !current_.active) jog_until(until);
  now_ = until;
}

void SimulatedDobot::start_jog(const Frame& f) {
  if (f.params.size() < 2) {
    ++malformed_;
    return;
  }
  const int cmd = f.params[1];
  jog_ = {};
  if (cmd < 1 || cmd > 8) return;  // 0 stops; 9, 10 are the rail, which this arm lacks
  jog_ = {true, f.params[0] != 0, (cmd - 1) / 2, cmd % 2 == 1 ? 1 : -1};
}

void SimulatedDobot::jog_until(double until) {
  while (jog_.active && now_ < until - 1e-12) {
    const double dt = std::min(0.02, until - now_);
    if (!jog_step(dt)) {
      jog_.active = false;  // the edge of the workspace: the jog stops there
      break;
    }
    now_ += dt;
  }
}

bool SimulatedDobot::jog_step(double dt) {
  const int k = jog_.axis;
  const double ratio = setting(id::kJogCommonParams, 0) / 100.0;
  const double v =
      setting(jog_.joint ? id::kJogJointParams : id::kJogCoordinateParams, k) * ratio * jog_.sign;
  const Eigen::Vector3d from = position();
  Joints next = joints_;
  double servo = j4_;
  if (k == 3) {
    servo += v * dt;  // R and J4 both turn the servo
  } else if (jog_.joint) {
    (k == 0 ? next.j1 : k == 1 ? next.j2 : next.j3) += v * dt;
    if (!inverse_kinematics(forward_kinematics(next, arm_), arm_, options_.limits).joints)
      return false;
  } else {
    Eigen::Vector3d to = from;
    to[k] += v * dt;
    const IkResult ik = inverse_kinematics(to, arm_, options_.limits);
    if (!ik.joints) return false;
    next = *ik.joints;
  }
  if (std::abs(servo) > 150.0) return false;
  joints_ = next;
  j4_ = servo;
  const Eigen::Vector3d to = position();
  ExecutedCommand* last = trace_.empty() ? nullptr : &trace_.back();
  const bool extend = last && last->id == id::kJogCmd && !jog_.joint &&
                      std::abs(last->end_s - now_) < 1e-9 &&
                      (last->to - last->from).normalized().dot((to - from).normalized()) > 0.999;
  if (extend) {
    last->to = to;
    last->end_s = now_ + dt;
    return true;
  }
  ExecutedCommand rec;
  rec.id = id::kJogCmd;
  rec.start_s = now_;
  rec.end_s = now_ + dt;
  rec.from = from;
  rec.to = to;
  rec.moved = true;
  trace_.push_back(rec);
  return true;
}

double SimulatedDobot::run_until_idle(double limit_s) {
  const double start = now_;
  while (now_ - start < limit_s) {
    if (!current_.active) start_next();
    if (!current_.active) break;
    now_ = std::max(now_, current_.end_s);
    finish_current();
  }
  return now_ - start;
}

}  // namespace suiboku::dobot
