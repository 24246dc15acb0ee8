#include "dobot/client.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "core/error.hpp"

namespace suiboku::dobot {

DobotClient::DobotClient(Link& link, const ClientOptions& options)
    : link_(link), options_(options) {
  options_.max_in_flight = std::clamp(options_.max_in_flight, 1, 32);
}

Frame DobotClient::request(const Frame& f) {
  link_.write(encode(f));
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(options_.reply_timeout_ms);
  while (true) {
    while (auto r = parser_.next())
      if (r->id == f.id) return *r;  // a stray reply to something else is dropped
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0)
      throw Error("the Dobot did not answer command " + std::to_string(f.id) + " within " +
                  std::to_string(options_.reply_timeout_ms) + " ms");
    parser_.feed(link_.read(static_cast<int>(left)));
  }
}

void DobotClient::connect(const Calibration& c) {
  const Frame version = request(get_device_version());
  if (version.params.size() < 3)
    throw Error("the device's version reply is malformed: not a Dobot Magician?");
  request(clear_alarms());
  request(queue_clear());
  request(set_end_effector_params(static_cast<float>(c.arm.tool_x_mm), 0.0f,
                                  static_cast<float>(c.arm.tool_z_mm), false));
  request(set_ptp_common_params(100.0f, 100.0f, false));
  const float v = static_cast<float>(c.travel_speed_mm_s),
              a = static_cast<float>(c.acceleration_mm_s2);
  request(set_ptp_coordinate_params(v, v, a, a, false));
  ptp_speed_ = c.travel_speed_mm_s;
  request(set_cp_params(a, static_cast<float>(c.drawing_speed_mm_s), a, false, false));
  executed_ = last_index_ = decode_queued_index(request(get_queue_current_index()));
  request(queue_start());
}

std::uint64_t DobotClient::executed_index() {
  executed_ = decode_queued_index(request(get_queue_current_index()));
  return executed_;
}

std::vector<int> DobotClient::alarms() {
  return decode_alarms(request(get_alarms()));
}

void DobotClient::throw_if_alarm(const std::string& when) {
  const std::vector<int> a = alarms();
  if (a.empty()) return;
  std::string names;
  for (const int code : a) names += (names.empty() ? "" : ", ") + alarm_name(code);
  throw Error("the Dobot raised an alarm " + when + ": " + names);
}

void DobotClient::wait_for_room(std::size_t room) {
  int idle_polls = 0;
  std::uint64_t seen = executed_;
  while (last_index_ - executed_ + room > static_cast<std::uint64_t>(options_.max_in_flight)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(options_.poll_ms));
    executed_index();
    if (executed_ == seen) {
      if (++idle_polls % 100 == 0) throw_if_alarm("while drawing");
    } else {
      seen = executed_;
      idle_polls = 0;
    }
  }
}

std::uint64_t DobotClient::send_queued(const Frame& f) {
  wait_for_room(1);
  const Frame r = request(f);
  last_index_ = decode_queued_index(r);
  return last_index_;
}

void DobotClient::draw(const RobotProgram& program, const Calibration& c,
                       const std::function<void(const DrawProgress&)>& progress) {
  double left = program.summary.time_s;
  const float a = static_cast<float>(c.acceleration_mm_s2);
  for (std::size_t k = 0; k < program.motions.size(); ++k) {
    const Motion& m = program.motions[k];
    const float x = static_cast<float>(m.target.x()), y = static_cast<float>(m.target.y()),
                z = static_cast<float>(m.target.z());
    switch (m.kind) {
      case MotionKind::Draw:
        send_queued(set_cp_cmd(true, x, y, z, static_cast<float>(m.speed_mm_s)));
        break;
      case MotionKind::Dwell:
        send_queued(set_wait_cmd(static_cast<std::uint32_t>(std::lround(m.duration_s * 1000.0))));
        break;
      default:
        if (m.speed_mm_s != ptp_speed_) {
          const float v = static_cast<float>(m.speed_mm_s);
          send_queued(set_ptp_coordinate_params(v, v, a, a, true));
          ptp_speed_ = m.speed_mm_s;
        }
        send_queued(set_ptp_cmd(PtpMode::MovlXyz, x, y, z, 0.0f));
        break;
    }
    left -= m.duration_s;
    if (progress) progress({k + 1, program.motions.size(), m.stroke_id, std::max(left, 0.0)});
  }
  // Wait for the arm to finish.
  int idle_polls = 0;
  std::uint64_t seen = executed_;
  while (executed_ < last_index_) {
    std::this_thread::sleep_for(std::chrono::milliseconds(options_.poll_ms));
    executed_index();
    if (executed_ == seen) {
      if (++idle_polls % 100 == 0) throw_if_alarm("while finishing");
    } else {
      seen = executed_;
      idle_polls = 0;
    }
  }
  throw_if_alarm("at the end");
}

}  // namespace suiboku::dobot
