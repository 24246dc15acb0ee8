#include "dobot/client.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "core/base/error.hpp"
#include "core/robot/resume.hpp"

namespace suiboku::dobot {
namespace {

using Clock = std::chrono::steady_clock;

// The reply's parameters have the size the request's reply must have (a frame whose corruption
// slipped past the checksum is treated as lost).
bool plausible(const Frame& request, const Frame& reply) {
  if (reply.id != request.id || reply.ctrl != request.ctrl) return false;
  const std::size_t n = reply.params.size();
  if (request.queued()) return n == 8;
  if (request.rw()) return n == 0;
  switch (request.id) {
    case id::kQueueCurrentIndex:
      return n == 8;
    case id::kQueueLeftSpace:
      return n == 4;
    case id::kPose:
      return n == 32;
    case id::kAlarms:
      return n == 16;
    case id::kDeviceVersion:
      return n == 3;
    default:
      return true;
  }
}

// Gets with IDs the drawing never uses otherwise: a late reply to one cannot pass for another.
const Frame& marker(unsigned k) {
  static const Frame markers[4] = {
      {id::kDeviceSN, kGet, {}},
      {id::kDeviceName, kGet, {}},
      {id::kDeviceVersion, kGet, {}},
      {id::kHomeParams, kGet, {}},
  };
  return markers[k % 4];
}

}  // namespace

DobotClient::DobotClient(Link& link, const ClientOptions& options)
    : link_(link), options_(options) {
  options_.max_in_flight = std::clamp(options_.max_in_flight, 1, 32);
}

std::optional<Frame> DobotClient::exchange(const Frame& f,
                                           const std::function<bool(const Frame&)>& ok) {
  link_.write(encode(f));
  const auto deadline = Clock::now() + std::chrono::milliseconds(options_.reply_timeout_ms);
  const auto take = [&]() -> std::optional<Frame> {
    while (auto r = parser_.next()) {
      if (plausible(f, *r) && (!ok || ok(*r))) return r;
      ++stats_.stale_replies;  // a late reply to an earlier request (or a marker)
    }
    return std::nullopt;
  };
  while (true) {
    if (auto r = take()) return r;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) break;
    parser_.feed(link_.read(static_cast<int>(left)));
  }
  // Silence: whatever is buffered is no frame in transit (14 bytes take 1.2 ms at 115200 baud)
  // but one whose corrupted Len waits for bytes that will not come — look behind it.
  while (parser_.buffered() > 0) {
    parser_.drop_partial();
    if (auto r = take()) return r;
  }
  return std::nullopt;
}

void DobotClient::resync() {
  // Zeros first: never a sync byte, they complete any frame the device's parser is stuck in
  // behind a corrupted Len (its checksum then fails and it looks behind it), and are dropped.
  static const std::vector<std::uint8_t> flush(kMaxLen + 4, 0x00);
  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    link_.write(flush);
    if (exchange(marker(marker_++), {})) return;
  }
  throw Error("the Dobot stopped answering (" + std::to_string(options_.max_attempts) +
              " requests in a row got no reply within " +
              std::to_string(options_.reply_timeout_ms) + " ms)");
}

Frame DobotClient::request(const Frame& f) {
  // While the device answers the resync, keep trying (a bad link loses many exchanges); a
  // silent one makes resync() give up.
  for (int attempt = 0; attempt < 4 * options_.max_attempts; ++attempt) {
    if (auto r = exchange(f, {})) return *r;
    ++stats_.timeouts;
    resync();
  }
  throw Error("the Dobot did not answer command " + std::to_string(f.id) + " within " +
              std::to_string(options_.reply_timeout_ms) + " ms, " +
              std::to_string(4 * options_.max_attempts) + " times");
}

void DobotClient::connect(const Calibration& c) {
  const Frame version = request(get_device_version());
  if (version.params.size() < 3)
    throw Error("the device's version reply is malformed: not a Dobot Magician?");
  request(clear_alarms());
  request(queue_force_stop());
  request(queue_clear());
  capacity_ = decode_left_space(request(get_queue_left_space()));
  if (capacity_ == 0) throw Error("the Dobot reports no room in its command queue");
  options_.max_in_flight = std::min(options_.max_in_flight, static_cast<int>(capacity_));
  request(set_end_effector_params(static_cast<float>(c.arm.tool_x_mm), 0.0f,
                                  static_cast<float>(c.arm.tool_z_mm), false));
  request(set_ptp_common_params(100.0f, 100.0f, false));
  const float v = static_cast<float>(c.travel_speed_mm_s),
              a = static_cast<float>(c.acceleration_mm_s2);
  request(set_ptp_coordinate_params(v, v, a, a, false));
  request(set_cp_params(a, static_cast<float>(c.drawing_speed_mm_s), a, false, false));
  request(queue_start());
  sync_index();
}

void DobotClient::sync_index() {
  // A cleared queue's indices are gone, not reused: the next command gets the index after the
  // last one ever taken, which only its ack tells. So a no-op (WAIT 0) is queued first and its
  // index learned — from its ack, or, if the ack is lost, from the executed index once it ran
  // (it is alone in the queue).
  const std::uint64_t before = executed_index();
  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    if (auto r = exchange(set_wait_cmd(0), {})) {
      last_index_ = decode_queued_index(*r);
    } else {
      ++stats_.timeouts;
      resync();
      const auto start = Clock::now();
      while (executed_index() == before &&
             decode_left_space(request(get_queue_left_space())) < capacity_ &&
             Clock::now() - start < std::chrono::seconds(5))
        std::this_thread::sleep_for(std::chrono::milliseconds(options_.poll_ms));
      if (executed_ == before) continue;  // never taken: queue it again
      last_index_ = executed_;
    }
    const auto start = Clock::now();
    while (executed_index() < last_index_) {
      if (std::chrono::duration<double>(Clock::now() - start).count() > options_.stall_s) {
        throw_if_alarm("after connecting");
        throw Error("the Dobot does not execute its queue (a WAIT of 0 ms did not finish)");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(options_.poll_ms));
    }
    return;
  }
  throw Error("the Dobot would not take a first queued command");
}

void DobotClient::home(const Eigen::Vector3d& at) {
  request(set_home_params(static_cast<float>(at.x()), static_cast<float>(at.y()),
                          static_cast<float>(at.z()), 0.0f, false));
  const std::uint64_t index = send_queued(set_home_cmd());
  const auto start = Clock::now();
  while (executed_index() < index) {
    if (!alarms().empty()) throw_if_alarm("while homing");
    if (std::chrono::duration<double>(Clock::now() - start).count() > options_.stall_s)
      throw Error("the Dobot did not finish homing within " +
                  std::to_string(static_cast<int>(options_.stall_s)) + " s");
    std::this_thread::sleep_for(std::chrono::milliseconds(5 * options_.poll_ms));
  }
}

std::uint64_t DobotClient::executed_index() {
  executed_ = decode_queued_index(request(get_queue_current_index()));
  return executed_;
}

std::uint64_t DobotClient::taken_index() {
  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    const std::uint64_t before = executed_index();
    const std::uint32_t left = decode_left_space(request(get_queue_left_space()));
    if (executed_index() != before) continue;  // one finished in between: read again
    if (left > capacity_)
      throw Error("the Dobot reports " + std::to_string(left) + " free queue slots of " +
                  std::to_string(capacity_));
    return before + (capacity_ - left);
  }
  throw Error("the Dobot's queue index would not hold still long enough to be read");
}

std::vector<int> DobotClient::alarms() {
  return decode_alarms(request(get_alarms()));
}

Eigen::Vector3d DobotClient::position() {
  const Pose p = decode_pose(request(get_pose()));
  return {p.x, p.y, p.z};
}

void DobotClient::throw_if_alarm(const std::string& when) {
  const std::vector<int> a = alarms();
  if (a.empty()) return;
  std::string names;
  for (const int code : a) names += (names.empty() ? "" : ", ") + alarm_name(code);
  throw Error("the Dobot raised an alarm " + when + ": " + names);
}

void DobotClient::force_stop() {
  request(queue_force_stop());
  request(queue_clear());
  executed_index();
  last_index_ = executed_;
}

std::uint64_t DobotClient::send_queued(const Frame& f) {
  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    const std::uint64_t expected = last_index_ + 1;
    if (auto r = exchange(
            f, [&](const Frame& reply) { return decode_queued_index(reply) == expected; })) {
      last_index_ = expected;
      return last_index_;
    }
    ++stats_.timeouts;
    resync();
    // No ack: the device's own count says whether it took the command.
    const std::uint64_t taken = taken_index();
    if (taken == expected) {
      ++stats_.lost_acks;
      last_index_ = expected;
      return last_index_;
    }
    if (taken != last_index_)
      throw Error("the Dobot's queue is out of step with this client: it has taken up to index " +
                  std::to_string(taken) + ", this client sent up to " +
                  std::to_string(last_index_) + " (is another program driving it?)");
    ++stats_.resent;  // not taken: sending it again cannot duplicate it
  }
  throw Error("the Dobot would not take a queued command after " +
              std::to_string(options_.max_attempts) + " tries");
}

void DobotClient::wait_until_idle(double max_s) {
  auto last_change = Clock::now();
  std::uint64_t seen = executed_index();
  while (true) {
    if (executed_ >= taken_index() || !alarms().empty()) return;
    if (executed_ != seen) {
      seen = executed_;
      last_change = Clock::now();
    } else if (std::chrono::duration<double>(Clock::now() - last_change).count() > max_s) {
      throw Error("the Dobot is still busy: its queue has not advanced for " +
                  std::to_string(static_cast<int>(max_s)) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

DrawOutcome DobotClient::draw(const RobotProgram& program, const Calibration& c,
                              const DrawListener& listener) {
  const std::vector<QueuedFrame> frames = queued_frames(program, c);
  const std::size_t n = program.motions.size();
  std::vector<std::uint64_t> last_frame(n, 0);
  for (std::size_t i = 0; i < frames.size(); ++i) last_frame[frames[i].motion] = i;
  const std::vector<bool> ends = stroke_ends(program);
  std::vector<double> left_after(n + 1, 0.0);
  for (std::size_t k = n; k-- > 0;)
    left_after[k] = left_after[k + 1] + program.motions[k].duration_s;
  const int strokes = static_cast<int>(std::count(ends.begin(), ends.end(), true));
  const std::uint64_t base = last_index_;
  if (listener.started) listener.started(base, last_frame);

  std::size_t done = 0;
  int strokes_done = 0;
  const auto update = [&] {
    const std::uint64_t executed_frames = executed_ > base ? executed_ - base : 0;
    bool changed = false;
    while (done < n && last_frame[done] < executed_frames) {
      changed = true;
      if (ends[done++]) {
        ++strokes_done;
        if (listener.stroke_finished) listener.stroke_finished(done);
      }
    }
    if (changed && listener.progress)
      listener.progress({done, n, strokes_done, strokes, left_after[done]});
  };
  auto last_progress = Clock::now(), last_poll = Clock::now();
  std::uint64_t seen = executed_;
  int idle_polls = 0;
  const auto wait_once = [&](const char* when) {
    std::this_thread::sleep_for(std::chrono::milliseconds(options_.poll_ms));
    executed_index();
    last_poll = Clock::now();
    update();
    if (executed_ != seen) {
      seen = executed_;
      idle_polls = 0;
      last_progress = Clock::now();
      return;
    }
    if (++idle_polls % 50 == 0) throw_if_alarm(when);
    if (std::chrono::duration<double>(Clock::now() - last_progress).count() > options_.stall_s)
      throw Error(std::string("the Dobot stopped executing ") + when + " (no progress for " +
                  std::to_string(static_cast<int>(options_.stall_s)) + " s, no alarm)");
  };

  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (stop_) {
      force_stop();
      return DrawOutcome::Stopped;
    }
    if (pause_ && i > 0 && frames[i].motion != frames[i - 1].motion && ends[frames[i - 1].motion]) {
      while (executed_ < last_index_) {
        if (stop_) {
          force_stop();
          return DrawOutcome::Stopped;
        }
        wait_once("while pausing");
      }
      pause_ = false;
      return DrawOutcome::Paused;
    }
    while (last_index_ - executed_ + 1 > static_cast<std::uint64_t>(options_.max_in_flight))
      wait_once("while drawing");
    if (send_queued(frames[i].frame) != base + i + 1)
      throw Error("the Dobot's queue index jumped: a command was lost or taken twice");
    // A client slower than the arm never waits for room: poll now and then all the same, so
    // finished strokes reach the journal.
    if (Clock::now() - last_poll > std::chrono::milliseconds(10 * options_.poll_ms)) {
      executed_index();
      last_poll = Clock::now();
    }
    update();
  }
  while (executed_ < last_index_) {
    if (stop_) {
      force_stop();
      return DrawOutcome::Stopped;
    }
    wait_once("while finishing");
  }
  update();
  throw_if_alarm("at the end");
  return DrawOutcome::Finished;
}

}  // namespace suiboku::dobot
