#include "dobot/client.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <thread>

#include "core/base/error.hpp"
#include "core/planning/resume.hpp"
#include "dobot/resync_padding.hpp"

namespace suiboku::dobot {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void sleep_ms(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

// The reply's parameters have the size the request's reply must have (a frame whose corruption
// slipped past the checksum is treated as lost).
bool well_sized(const Frame& request, const Frame& reply) {
  if (reply.id != request.id || reply.ctrl != request.ctrl) return false;
  const std::size_t n = reply.params.size();
  if (request.queued()) return n == 8;
  if (request.rw()) return n == 0;
  switch (request.id) {
    case id::kQueueCurrentIndex:
      return n == 8;
    case id::kQueueLeftSpace:
    case id::kDeviceTime:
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

// Within the Magician's reach (320 mm) with any tool, joints within a turn: a pose outside is a
// corrupted reply, not a place the arm can be.
bool plausible_pose(const Pose& p) {
  for (const float v : {p.x, p.y, p.z, p.r, p.j1, p.j2, p.j3, p.j4})
    if (!std::isfinite(v) || std::abs(v) > 400.0f) return false;
  return std::hypot(p.x, p.y) <= 400.0f && p.z >= -250.0f && p.z <= 350.0f;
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

std::string parameter_name(std::uint8_t id) {
  switch (id) {
    case id::kEndEffectorParams:
      return "tool offset (SetEndEffectorParams)";
    case id::kPtpCommonParams:
      return "PTP ratios (SetPTPCommonParams)";
    case id::kPtpCoordinateParams:
      return "PTP speed (SetPTPCoordinateParams)";
    case id::kCpParams:
      return "CP parameters (SetCPParams)";
    case id::kHomeParams:
      return "home position (SetHOMEParams)";
    default:
      return "parameter " + std::to_string(id);
  }
}

}  // namespace

DobotClient::DobotClient(Link& link, const ClientOptions& options)
    : link_(link), options_(options) {
  options_.max_in_flight = std::clamp(options_.max_in_flight, 1, 32);
}

void DobotClient::fail(DrawFailure kind, const std::string& message) {
  failure_ = kind;
  throw Error(message);
}

void DobotClient::write(const std::vector<std::uint8_t>& bytes) {
  try {
    link_.write(bytes);
  } catch (const Error& e) {
    fail(DrawFailure::LinkLost, e.what());
  }
}

std::optional<Frame> DobotClient::take_reply(const Frame& f,
                                             const std::function<bool(const Frame&)>& ok,
                                             bool& implausible) {
  while (auto r = parser_.next()) {
    if (!well_sized(f, *r)) {
      ++stats_.stale_replies;  // a late reply to an earlier request (or a marker)
      continue;
    }
    if (!believable(*r)) {
      // Damage the checksum let through, or a forgery: a link fault, never a fact.
      ++stats_.implausible;
      implausible = true;
      return std::nullopt;
    }
    if (ok && !ok(*r)) {
      ++stats_.stale_replies;  // e.g. a late ack of an earlier queued command
      continue;
    }
    return r;
  }
  return std::nullopt;
}

std::optional<Frame> DobotClient::exchange(const Frame& f,
                                           const std::function<bool(const Frame&)>& ok) {
  const std::vector<std::uint8_t> bytes = encode(f);
  write(bytes);
  last_sent_ = bytes;
  const auto deadline = Clock::now() + std::chrono::milliseconds(options_.reply_timeout_ms);
  bool implausible = false;
  while (true) {
    if (auto r = take_reply(f, ok, implausible)) {
      last_sent_.clear();
      return r;
    }
    if (implausible) {
      last_sent_.clear();  // the device answered: its parser is not stuck in the frame
      return std::nullopt;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) break;
    try {
      parser_.feed(link_.read(static_cast<int>(left)));
    } catch (const Error& e) {
      fail(DrawFailure::LinkLost, e.what());
    }
  }
  // Silence: whatever is buffered is no frame in transit (14 bytes take 1.2 ms at 115200 baud)
  // but one whose corrupted Len waits for bytes that will not come — look behind it.
  while (parser_.buffered() > 0 && !implausible) {
    parser_.drop_partial();
    if (auto r = take_reply(f, ok, implausible)) {
      last_sent_.clear();
      return r;
    }
  }
  return std::nullopt;
}

void DobotClient::resync() {
  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    // The device's parser may sit in the last frame sent, damaged: padding that completes no
    // damaged form of it into a valid frame, then the marker.
    if (!last_sent_.empty()) write(resync_padding(last_sent_));
    if (exchange(marker(marker_++), {})) return;
  }
  fail(DrawFailure::Silent, link_.name() + ": the Dobot stopped answering (" +
                                std::to_string(options_.max_attempts) +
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
  fail(DrawFailure::Silent, link_.name() + ": the Dobot did not answer command " +
                                std::to_string(f.id) + " within " +
                                std::to_string(options_.reply_timeout_ms) + " ms, " +
                                std::to_string(4 * options_.max_attempts) + " times");
}

bool DobotClient::believable(const Frame& r) {
  if (r.id == id::kQueueCurrentIndex || r.queued()) {
    const std::uint64_t v = Reader(r.params).u64();
    if (r.id == id::kQueueCurrentIndex && v < executed_) return false;  // never backwards
    return !bound_ || v <= *bound_;
  }
  if (r.id == id::kQueueLeftSpace && !r.rw()) return Reader(r.params).u32() <= capacity_;
  if (r.id == id::kPose && !r.rw()) return plausible_pose(decode_pose(r));
  return true;
}

Frame DobotClient::identify() {
  // GetDeviceVersion until a Magician's 3-byte answer comes; a port that echoes the request or
  // answers something else until identify_s is not a Magician, one that stays silent is not on.
  const Frame ask = get_device_version();
  const std::vector<std::uint8_t> mine = encode(ask);
  const auto start = Clock::now();
  bool echoed = false, foreign = false;
  const int wait_ms = std::clamp(options_.reply_timeout_ms, 200, 1000);
  while (seconds_since(start) < options_.identify_s) {
    if (!last_sent_.empty()) write(resync_padding(last_sent_));
    write(mine);
    last_sent_ = mine;
    std::vector<std::uint8_t> heard;
    for (const auto until = Clock::now() + std::chrono::milliseconds(wait_ms);
         Clock::now() < until;) {
      try {
        const auto b = link_.read(10);
        heard.insert(heard.end(), b.begin(), b.end());
        parser_.feed(b);
      } catch (const Error& e) {
        fail(DrawFailure::LinkLost, e.what());
      }
      while (auto r = parser_.next()) {
        if (well_sized(ask, *r)) {
          last_sent_.clear();
          return *r;
        }
        if (*r == ask) echoed = true;
      }
    }
    if (std::search(heard.begin(), heard.end(), mine.begin(), mine.end()) != heard.end())
      echoed = true;
    foreign = foreign || !heard.empty();
    if (echoed && seconds_since(start) > 1.0) break;  // an echo does not become a Magician
  }
  if (echoed)
    fail(DrawFailure::Refused, link_.name() +
                                   " is not a Dobot Magician: it echoes what it is sent (a "
                                   "loopback or a terminal with echo on?)");
  if (foreign)
    fail(DrawFailure::Refused,
         link_.name() + " is not a Dobot Magician: it answers, but not in the Magician's protocol");
  fail(DrawFailure::Refused,
       link_.name() + " does not answer: is the Dobot switched on, and is " + "this its port?");
}

void DobotClient::set_verified(const Frame& set) {
  // An immediate set's reply carries nothing, so a frame damaged into another valid one would be
  // acked all the same: read the parameters back and send again until the device holds them.
  const Frame get{set.id, kGet, {}};
  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    request(set);
    const Frame held = request(get);
    if (held.params.size() >= set.params.size() &&
        std::equal(set.params.begin(), set.params.end(), held.params.begin()))
      return;
    ++stats_.readback_mismatches;
  }
  fail(DrawFailure::Refused, link_.name() + ": the Dobot does not keep its " +
                                 parameter_name(set.id) + " as sent (" +
                                 std::to_string(options_.max_attempts) + " read-backs differed)");
}

bool DobotClient::connect(const Calibration& c) {
  identify();
  request(clear_alarms());
  request(queue_force_stop());
  request(queue_clear());
  // The queue is empty now: its free space is its capacity (two reads alike).
  capacity_ = 1024;
  for (std::uint32_t a = 0, b = 1; a != b;) {
    a = decode_left_space(request(get_queue_left_space()));
    b = decode_left_space(request(get_queue_left_space()));
    capacity_ = a;
  }
  if (capacity_ == 0) fail(DrawFailure::Refused, "the Dobot reports no room in its command queue");
  options_.max_in_flight = std::min(options_.max_in_flight, static_cast<int>(capacity_));
  set_verified(set_end_effector_params(static_cast<float>(c.arm.tool_x_mm), 0.0f,
                                       static_cast<float>(c.arm.tool_z_mm), false));
  set_verified(set_ptp_common_params(100.0f, 100.0f, false));
  const float v = static_cast<float>(c.travel_speed_mm_s),
              a = static_cast<float>(c.acceleration_mm_s2);
  set_verified(set_ptp_coordinate_params(v, v, a, a, false));
  set_verified(set_cp_params(a, static_cast<float>(c.drawing_speed_mm_s), a, false, false));
  request(queue_start());
  return sync_index();
}

std::uint64_t DobotClient::read_index() {
  return decode_queued_index(request(get_queue_current_index()));
}

std::uint64_t DobotClient::settled_index() {
  // Two successive reads alike: the index now (the queue is idle), verified.
  for (std::uint64_t a = read_index();;) {
    const std::uint64_t b = read_index();
    previous_read_ = b;
    if (a == b) {
      executed_ = std::max(executed_, a);
      return a;
    }
    a = b;
  }
}

bool DobotClient::sync_index() {
  // A cleared queue's indices are gone, not reused: the next command gets the index after the
  // last one ever taken, which only its ack tells. So a no-op (WAIT 0) is queued first and its
  // index learned — from its ack, or, if the ack is lost, from the executed index once the queue
  // is empty again (it is alone in the queue).
  bound_.reset();
  const std::uint64_t before = settled_index();
  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    if (auto r = exchange(set_wait_cmd(0),
                          [&](const Frame& a) { return decode_queued_index(a) > before; })) {
      last_index_ = decode_queued_index(*r);
    } else {
      ++stats_.timeouts;
      resync();
      const auto start = Clock::now();
      while (decode_left_space(request(get_queue_left_space())) < capacity_ &&
             seconds_since(start) < 5.0)
        sleep_ms(options_.poll_ms);
      const std::uint64_t now = settled_index();
      if (now == before) continue;  // never taken: queue it again
      last_index_ = now;
    }
    bound_ = last_index_;
    return wait_for(last_index_, options_.stall_s, "after connecting");
  }
  fail(DrawFailure::Silent, "the Dobot would not take a first queued command");
}

bool DobotClient::wait_for(std::uint64_t index, double max_s, const std::string& when) {
  const auto start = Clock::now();
  while (executed_index() < index) {
    if (stop_) {
      force_stop();
      return false;
    }
    if (pause_) return false;
    if (seconds_since(start) > max_s) {
      throw_if_alarm(when);
      fail(DrawFailure::Stuck, "the Dobot did not finish its queue " + when + " within " +
                                   std::to_string(static_cast<int>(max_s)) + " s");
    }
    sleep_ms(options_.poll_ms);
  }
  return true;
}

bool DobotClient::home(const Eigen::Vector3d& at) {
  set_verified(set_home_params(static_cast<float>(at.x()), static_cast<float>(at.y()),
                               static_cast<float>(at.z()), 0.0f, false));
  const std::uint64_t index = send_queued(set_home_cmd());
  return wait_for(index, 60.0 + options_.stall_s, "while homing");
}

bool DobotClient::move_to(const Eigen::Vector3d& target) {
  const Pose now = pose();
  const std::uint64_t index = send_queued(
      set_ptp_cmd(PtpMode::MovlXyz, static_cast<float>(target.x()), static_cast<float>(target.y()),
                  static_cast<float>(target.z()), now.r));
  const bool done = wait_for(index, 60.0 + options_.stall_s, "while moving");
  throw_if_alarm("while moving");
  return done;
}

void DobotClient::jog(bool joint, std::uint8_t cmd) {
  request(set_jog_cmd(joint, cmd));
}

Pose DobotClient::pose() {
  return decode_pose(request(get_pose()));
}

std::uint64_t DobotClient::executed_index() {
  const std::uint64_t v = read_index();
  // The lesser of two successive reads: a single forged reply can never advance it.
  if (previous_read_) executed_ = std::max(executed_, std::min(*previous_read_, v));
  previous_read_ = v;
  return executed_;
}

std::optional<std::uint64_t> DobotClient::read_taken() {
  const std::uint64_t before = read_index();
  const std::uint32_t left = decode_left_space(request(get_queue_left_space()));
  if (read_index() != before) return std::nullopt;  // one finished in between: read again
  return before + (capacity_ - left);
}

std::uint64_t DobotClient::taken_index() {
  // Read twice alike: one corrupted reply that kept its checksum cannot decide a resend.
  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    const auto a = read_taken();
    if (!a || a != read_taken()) continue;
    executed_index();
    return *a;
  }
  fail(DrawFailure::Silent, "the Dobot's queue index would not hold still long enough to be read");
}

std::uint64_t DobotClient::taken_after_lost_ack(std::uint64_t expected) {
  // Only two answers are possible — taken (expected) or not (expected − 1) — so a count that is
  // one of them is believed from a single consistent read (a forgery would have to hit one of two
  // values out of 2^64); anything else is read again before it is called out of step.
  for (int attempt = 0; attempt < 3; ++attempt)
    if (const auto t = read_taken(); t && (*t == expected || *t + 1 == expected)) return *t;
  return taken_index();
}

std::uint32_t DobotClient::device_time_ms() {
  return Reader(request(Frame{id::kDeviceTime, kGet, {}}).params).u32();
}

std::vector<int> DobotClient::alarms() {
  const std::vector<int> first = decode_alarms(request(get_alarms()));
  if (first.empty()) return first;
  // A latched alarm stays: what two reads agree on (a corrupted bitmap does not stop a drawing).
  const std::vector<int> second = decode_alarms(request(get_alarms()));
  std::vector<int> both;
  std::set_intersection(first.begin(), first.end(), second.begin(), second.end(),
                        std::back_inserter(both));
  return both;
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
  fail(DrawFailure::Alarm, "the Dobot raised an alarm " + when + ": " + names);
}

void DobotClient::force_stop() {
  request(queue_force_stop());
  request(queue_clear());
  // Nothing is queued now: what was taken and not executed is gone.
  last_index_ = settled_index();
  bound_ = last_index_;
}

std::uint64_t DobotClient::send_queued(const Frame& f) {
  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    const std::uint64_t expected = last_index_ + 1;
    bound_ = expected;  // while it is in doubt, the device may have taken and run it
    if (exchange(f, [&](const Frame& reply) { return decode_queued_index(reply) == expected; })) {
      last_index_ = expected;
      bound_ = last_index_;
      return last_index_;
    }
    ++stats_.timeouts;
    resync();
    // No ack: the device's own count says whether it took the command.
    const std::uint64_t taken = taken_after_lost_ack(expected);
    if (taken == expected) {
      ++stats_.lost_acks;
      last_index_ = expected;
      bound_ = last_index_;
      return last_index_;
    }
    if (taken != last_index_)
      fail(DrawFailure::Refused,
           "the Dobot's queue is out of step with this client: it has taken up to index " +
               std::to_string(taken) + ", this client sent up to " + std::to_string(last_index_) +
               " (is another program driving it?)");
    ++stats_.resent;  // not taken: sending it again cannot duplicate it
  }
  fail(DrawFailure::Silent, "the Dobot would not take a queued command after " +
                                std::to_string(options_.max_attempts) + " tries");
}

bool DobotClient::wait_until_idle(double max_s) {
  auto last_change = Clock::now();
  std::uint64_t seen = executed_index();
  while (true) {
    if (stop_) {
      force_stop();
      return false;
    }
    if (pause_) return false;
    if (executed_ >= taken_index() || !alarms().empty()) return true;
    if (executed_ != seen) {
      seen = executed_;
      last_change = Clock::now();
    } else if (seconds_since(last_change) > max_s) {
      fail(DrawFailure::Stuck, "the Dobot is still busy: its queue has not advanced for " +
                                   std::to_string(static_cast<int>(max_s)) + " s");
    }
    sleep_ms(50);
  }
}

// One drawing's frames and where the streaming stands.
struct DobotClient::Streaming {
  const RobotProgram& program;
  const DrawListener& listener;
  std::vector<QueuedFrame> frames;
  std::vector<std::uint64_t> last_frame;
  std::vector<bool> ends;
  std::vector<double> left_after;
  int strokes = 0, strokes_done = 0;
  std::uint64_t base = 0, seen = 0;
  std::size_t done = 0;
  int idle_polls = 0;
  Clock::time_point last_progress = Clock::now(), last_poll = Clock::now();

  Streaming(const RobotProgram& p, const Calibration& c, const DrawListener& l)
      : program(p), listener(l), frames(queued_frames(p, c)), ends(stroke_ends(p)) {
    const std::size_t n = p.motions.size();
    last_frame.assign(n, 0);
    for (std::size_t i = 0; i < frames.size(); ++i) last_frame[frames[i].motion] = i;
    left_after.assign(n + 1, 0.0);
    for (std::size_t k = n; k-- > 0;) left_after[k] = left_after[k + 1] + p.motions[k].duration_s;
    strokes = static_cast<int>(std::count(ends.begin(), ends.end(), true));
  }
  // Motions whose last frame the verified executed index covers are done.
  void update(std::uint64_t executed) {
    const std::uint64_t executed_frames = executed > base ? executed - base : 0;
    const std::size_t n = program.motions.size();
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
  }
  // How long the motion in progress may take before the queue counts as stuck.
  double patience_s(double margin_s) const {
    const std::size_t k = std::min(done, program.motions.size() - 1);
    return 2.0 * program.motions[k].duration_s + margin_s;
  }
};

bool DobotClient::wait_poll(Streaming& s, const char* when) {
  if (stop_) {
    force_stop();
    return false;
  }
  sleep_ms(options_.poll_ms);
  executed_index();
  s.last_poll = Clock::now();
  s.update(executed_);
  if (executed_ != s.seen) {
    s.seen = executed_;
    s.idle_polls = 0;
    s.last_progress = Clock::now();
    return true;
  }
  if (++s.idle_polls % 50 == 0) throw_if_alarm(when);
  if (seconds_since(s.last_progress) > s.patience_s(options_.stall_s)) {
    throw_if_alarm(when);
    fail(DrawFailure::Stuck,
         std::string("the Dobot's queue is stuck ") + when + " (no progress for " +
             std::to_string(static_cast<int>(seconds_since(s.last_progress))) + " s, no alarm)");
  }
  return true;
}

std::optional<DrawOutcome> DobotClient::stream(Streaming& s) {
  for (std::size_t i = 0; i < s.frames.size(); ++i) {
    if (stop_) {
      force_stop();
      return DrawOutcome::Stopped;
    }
    const bool at_stroke_end =
        i == 0 || (s.frames[i].motion != s.frames[i - 1].motion && s.ends[s.frames[i - 1].motion]);
    if (pause_ && at_stroke_end) {
      while (executed_ < last_index_)
        if (!wait_poll(s, "while pausing")) return DrawOutcome::Stopped;
      pause_ = false;
      return DrawOutcome::Paused;
    }
    while (last_index_ - executed_ + 1 > static_cast<std::uint64_t>(options_.max_in_flight))
      if (!wait_poll(s, "while drawing")) return DrawOutcome::Stopped;
    if (send_queued(s.frames[i].frame) != s.base + i + 1)
      fail(DrawFailure::Refused,
           "the Dobot's queue index jumped: a command was lost or taken twice");
    // A client slower than the arm never waits for room: poll now and then all the same, so
    // finished strokes reach the journal.
    if (Clock::now() - s.last_poll > std::chrono::milliseconds(10 * options_.poll_ms)) {
      executed_index();
      s.last_poll = Clock::now();
    }
    s.update(executed_);
  }
  return std::nullopt;
}

DrawOutcome DobotClient::draw(const RobotProgram& program, const Calibration& c,
                              const DrawListener& listener) {
  Streaming s(program, c, listener);
  s.base = last_index_;
  s.seen = executed_;
  if (listener.started) listener.started(s.base, s.last_frame);
  if (const auto outcome = stream(s)) return *outcome;
  while (executed_ < last_index_)
    if (!wait_poll(s, "while finishing")) return DrawOutcome::Stopped;
  s.update(executed_);
  throw_if_alarm("at the end");
  return DrawOutcome::Finished;
}

}  // namespace suiboku::dobot
