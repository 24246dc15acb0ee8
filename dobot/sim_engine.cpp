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

// x, y, z in order (function arguments would be read in an unspecified order).
Eigen::Vector3d read_xyz(Reader& r) {
  const double x = r.f32();
  const double y = r.f32();
  const double z = r.f32();
  return {x, y, z};
}

}  // namespace

SimulatedDobot::SimulatedDobot(const SimOptions& options)
    : options_(options), joints_(options.start) {}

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
  if (f.rw() && f.queued()) {
    if (queued_or_running() >= options_.queue_capacity) {
      if (options_.when_full == QueueFullMode::NoAck) return {};
      return encode(reply(f, Params().u64(next_index_)));  // acked, yet dropped
    }
    const std::uint64_t index = next_index_++;
    queue_.push_back({index, f});
    return encode(reply(f, Params().u64(index)));
  }
  if (f.rw()) {  // immediate sets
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
        if (current_.active) {
          // Stop where the brush is now; the command does not count as finished.
          const double u =
              current_.end_s > current_.start_s
                  ? std::clamp((now_ - current_.start_s) / (current_.end_s - current_.start_s), 0.0,
                               1.0)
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
        executing_ = false;
        break;
      case id::kQueueClear:
        queue_.clear();
        run_ = {};
        break;
      case id::kEndEffectorParams:
        try {
          Reader r(f.params);
          arm_.tool_x_mm = r.f32();
          r.f32();
          arm_.tool_z_mm = r.f32();
        } catch (const std::out_of_range&) {
        }
        break;
      case id::kPtpCoordinateParams:
        try {
          Reader r(f.params);
          ptp_velocity_ = r.f32();
          r.f32();
          ptp_acceleration_ = r.f32();
        } catch (const std::out_of_range&) {
        }
        break;
      case id::kPtpCommonParams:
        try {
          Reader r(f.params);
          ptp_velocity_ratio_ = r.f32();
          ptp_acceleration_ratio_ = r.f32();
        } catch (const std::out_of_range&) {
        }
        break;
      case id::kCpParams:
        try {
          Reader r(f.params);
          cp_plan_acc_ = r.f32();
          cp_junction_vel_ = r.f32();
        } catch (const std::out_of_range&) {
        }
        break;
      case id::kHomeParams:
        try {
          Reader r(f.params);
          for (float& v : home_) v = r.f32();
        } catch (const std::out_of_range&) {
        }
        break;
      default:
        break;
    }
    return encode(reply(f));
  }
  switch (f.id) {  // gets
    case id::kDeviceVersion:
      return encode(reply(f, Params().u8(3).u8(1).u8(2)));
    case id::kPose: {
      const Eigen::Vector3d p = position();
      Params q;
      q.f32(static_cast<float>(p.x()))
          .f32(static_cast<float>(p.y()))
          .f32(static_cast<float>(p.z()));
      q.f32(static_cast<float>(joints_.j1)).f32(static_cast<float>(joints_.j1));
      q.f32(static_cast<float>(joints_.j2)).f32(static_cast<float>(joints_.j3)).f32(0.0f);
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
    case id::kEndEffectorParams:
      return encode(reply(f, Params()
                                 .f32(static_cast<float>(arm_.tool_x_mm))
                                 .f32(0.0f)
                                 .f32(static_cast<float>(arm_.tool_z_mm))));
    default:
      return encode(reply(f));
  }
}

bool SimulatedDobot::target_of(const Frame& f, Eigen::Vector3d& target) const {
  try {
    Reader r(f.params);
    if (f.id == id::kPtpCmd) {
      const auto mode = static_cast<PtpMode>(r.u8());
      const Eigen::Vector3d v = read_xyz(r);
      switch (mode) {
        case PtpMode::MovlInc:
        case PtpMode::MovjXyzInc:
          target = position() + v;
          return true;
        case PtpMode::JumpAngle:
        case PtpMode::MovjAngle:
        case PtpMode::MovlAngle:
          target = forward_kinematics({v.x(), v.y(), v.z()}, arm_);
          return true;
        case PtpMode::MovjInc:
          target = forward_kinematics({joints_.j1 + v.x(), joints_.j2 + v.y(), joints_.j3 + v.z()},
                                      arm_);
          return true;
        default:
          target = v;
          return true;
      }
    }
    if (f.id == id::kCpCmd) {
      const bool absolute = r.u8() != 0;
      const Eigen::Vector3d v = read_xyz(r);  // the 14-byte variant stops here
      target = absolute ? v : position() + v;
      return true;
    }
    if (f.id == id::kHomeCmd) {
      target = Eigen::Vector3d(home_[0], home_[1], home_[2]);
      return true;
    }
    if (f.id == id::kArcCmd) {
      for (int i = 0; i < 4; ++i) r.f32();
      target = read_xyz(r);
      return true;
    }
  } catch (const std::out_of_range&) {
  }
  return false;
}

void SimulatedDobot::start_next() {
  while (!current_.active && executing_ && alarms_.empty() && !queue_.empty()) {
    const Queued q = queue_.front();
    queue_.pop_front();
    const Frame& f = q.frame;
    ExecutedCommand rec;
    rec.index = q.index;
    rec.id = f.id;
    rec.start_s = now_;
    rec.from = position();
    Eigen::Vector3d target;
    if (f.id == id::kWaitCmd) {
      double ms = 0.0;
      try {
        ms = Reader(f.params).u32();
      } catch (const std::out_of_range&) {
      }
      current_ = {true, q, rec.from, rec.from, now_, now_ + ms / 1000.0};
      return;
    }
    if (!target_of(f, target)) {
      // A queued set of parameters (or something without motion): applies at once.
      Frame immediate = f;
      immediate.ctrl = kSet;
      answer(immediate);
      executed_ = q.index;
      rec.end_s = now_;
      rec.to = rec.from;
      trace_.push_back(rec);
      maybe_inject_alarm();
      continue;
    }
    const IkResult ik = inverse_kinematics(target, arm_, options_.limits);
    if (!ik.joints) {
      const int code = ik.problem.find("reach") != std::string::npos ? 0x11 : 0x12;
      alarms_.push_back(code);
      executing_ = false;
      rec.end_s = now_;
      rec.to = target;
      rec.alarm = code;
      trace_.push_back(rec);
      run_ = {};
      return;
    }
    const double dist = (target - rec.from).norm();
    if (is_cp(f)) {
      if (run_.left == 0) {
        // A new blended run: this CP command and every CP command right behind it.
        run_ = {};
        run_.start_s = now_;
        Eigen::Vector3d at = rec.from, next;
        run_.length = dist;
        at = target;
        run_.left = 1;
        for (const Queued& behind : queue_) {
          if (!is_cp(behind.frame) || !target_of(behind.frame, next)) break;
          run_.length += (next - at).norm();
          at = next;
          ++run_.left;
        }
        run_.end = at;
        float v = 0.0f;
        if (f.params.size() >= 17) v = Reader(std::span(f.params).subspan(13)).f32();
        run_.speed = v > 0.0f ? v : cp_junction_vel_;
        run_.accel = cp_plan_acc_;
      } else {
        extend_run();
      }
      const TrapezoidProfile p = trapezoid(run_.length, run_.speed, run_.accel);
      const double t0 = time_at(p, run_.done), t1 = time_at(p, run_.done + dist);
      current_ = {true, q, rec.from, target, run_.start_s + t0, run_.start_s + t1};
      run_.done += dist;
      --run_.left;
      return;
    }
    run_ = {};
    const double v = ptp_velocity_ * ptp_velocity_ratio_ / 100.0,
                 a = ptp_acceleration_ * ptp_acceleration_ratio_ / 100.0;
    current_ = {true, q, rec.from, target, now_, now_ + trapezoid(dist, v, a).duration()};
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
  if (rec.moved)
    if (const auto ik = inverse_kinematics(current_.to, arm_, options_.limits); ik.joints)
      joints_ = *ik.joints;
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
  now_ = until;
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
