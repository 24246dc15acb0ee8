// The client against dobot-sim over its pseudo-terminal.
#include "dobot/client.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/base/error.hpp"
#include "core/planning/resume.hpp"
#include "dobot/pty.hpp"
#include "tests/dobot/engine_link.hpp"
#include "tests/support/sim_process.hpp"
#include "tests/support/strokes.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;
using namespace suiboku::dobot;

namespace {

Motion move_to(MotionKind kind, double x, double y, double z, double speed) {
  Motion m;
  m.kind = kind;
  m.target = {x, y, z};
  m.speed_mm_s = speed;
  return m;
}

}  // namespace

TEST(DobotClient, DrawsAProgramAndStopsWithTheAlarmsName) {
  test::TempDir dir;
  const Calibration c;
  test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                       {"--time-scale", "20", "--trace", dir.file("trace.json").string()});
  auto link = open_link(sim.port());
  DobotClient client(*link);
  client.connect(c);
  // A short program: travel, lower, a CP run, lift.
  RobotProgram p;
  p.motions = {move_to(MotionKind::Travel, 230, 0, 5, 150),
               move_to(MotionKind::Lower, 230, 0, -25, 150)};
  for (int k = 1; k <= 20; ++k) p.motions.push_back(move_to(MotionKind::Draw, 230 + k, 0, -25, 80));
  p.motions.push_back(move_to(MotionKind::Lift, 250, 0, 5, 150));
  std::size_t calls = 0, last_done = 0;
  DrawListener listener;
  listener.progress = [&](const DrawProgress& g) {
    ++calls;
    EXPECT_EQ(g.motions, p.motions.size());
    EXPECT_GT(g.motions_done, last_done);  // progress only moves forward
    last_done = g.motions_done;
  };
  EXPECT_EQ(client.draw(p, c, listener), DrawOutcome::Finished);
  EXPECT_GE(calls, 1u);
  EXPECT_EQ(last_done, p.motions.size());
  EXPECT_TRUE(client.alarms().empty());
  // A target the arm cannot reach (bypassing the planner's check, which would refuse it): the
  // simulated arm latches "plan: inverse calc (unreachable)" and the client stops naming it.
  RobotProgram bad;
  bad.motions = {move_to(MotionKind::Travel, 400, 0, 5, 150),
                 move_to(MotionKind::Travel, 230, 0, 5, 150)};
  try {
    client.draw(bad, c);
    FAIL() << "drew past an alarm";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("plan: inverse calc (unreachable)"), std::string::npos)
        << e.what();
  }
  link.reset();
  EXPECT_EQ(sim.stop(), 0);
  const auto trace = nlohmann::json::parse(test::read_text(dir.file("trace.json")))["commands"];
  std::size_t moved = 0;
  for (const auto& t : trace) moved += t["moved"].get<bool>();
  EXPECT_EQ(moved, p.motions.size());
  EXPECT_EQ(trace.back()["alarm"], 0x11);
}

TEST(DobotClient, ASilentDeviceIsATimeoutNotAHang) {
  // A pseudo-terminal nobody answers on.
  PseudoTerminal silent;
  auto link = open_link(silent.slave_path());
  ClientOptions o;
  o.reply_timeout_ms = 200;
  o.max_attempts = 3;
  DobotClient client(*link, o);
  try {
    client.request(get_pose());
    FAIL() << "got a reply from nobody";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("stopped answering (3 requests in a row got no reply "
                                         "within 200 ms)"),
              std::string::npos)
        << e.what();
  }
  // The request went out once, then the resync's three markers: gets with IDs of their own.
  std::vector<std::uint8_t> wire;
  for (auto b = silent.read(100); !b.empty(); b = silent.read(50))
    wire.insert(wire.end(), b.begin(), b.end());
  FrameParser parser;
  parser.feed(wire);
  std::vector<Frame> sent;
  while (auto f = parser.next()) sent.push_back(*f);
  ASSERT_EQ(sent.size(), 4u);
  EXPECT_EQ(sent[0], get_pose());
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_EQ(sent[i].ctrl, kGet);
    EXPECT_NE(sent[i].id, id::kPose);
  }
  EXPECT_NE(sent[1].id, sent[2].id);
  test::TempDir dir;
  EXPECT_THROW(open_link(dir.file("no-such-port").string()), Error);
}

namespace {

// The CP targets the simulated arm executed, in order.
std::vector<Eigen::Vector3d> executed_draws(const std::filesystem::path& trace) {
  std::vector<Eigen::Vector3d> out;
  const auto doc = nlohmann::json::parse(test::read_text(trace));  // kept: the loop refers into it
  for (const auto& t : doc["commands"])
    if (t["id"] == id::kCpCmd && t["moved"].get<bool>())
      out.emplace_back(t["to"][0].get<double>(), t["to"][1].get<double>(),
                       t["to"][2].get<double>());
  return out;
}

std::vector<Eigen::Vector3d> planned_draws(const RobotProgram& p) {
  std::vector<Eigen::Vector3d> out;
  for (const Motion& m : p.motions)
    if (m.kind == MotionKind::Draw) out.push_back(m.target);
  return out;
}

void expect_same_path(const std::vector<Eigen::Vector3d>& executed,
                      const std::vector<Eigen::Vector3d>& planned) {
  ASSERT_EQ(executed.size(), planned.size());
  for (std::size_t i = 0; i < planned.size(); ++i)
    ASSERT_LT((executed[i] - planned[i]).norm(), 1e-3) << i;  // float32 on the wire
}

}  // namespace

TEST(DobotClient, LostAndLateAcksAreReconciledNeverBlindlyResent) {
  test::TempDir dir;
  const Calibration c;
  const RobotProgram p = plan_program(test::wavy_strokes(InkStyle::NoutanThick, 1), c);
  test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                       {"--time-scale", "50", "--corrupt-rate", "0.01", "--reply-delay", "0:25",
                        "--seed", "11", "--trace", dir.file("trace.json").string()});
  auto link = open_link(sim.port());
  ClientOptions o;
  o.reply_timeout_ms = 20;
  DobotClient client(*link, o);
  client.connect(c);
  EXPECT_EQ(client.draw(p, c), DrawOutcome::Finished);
  const LinkStats s = client.stats();
  std::cout << "timeouts " << s.timeouts << ", lost acks " << s.lost_acks << ", resent " << s.resent
            << ", late replies " << s.stale_replies << "\n";
  EXPECT_GT(s.lost_acks, 0u);  // taken, ack lost: counted, not sent again
  EXPECT_GT(s.resent, 0u);     // never taken: sent again
  link.reset();
  ASSERT_EQ(sim.stop(), 0);
  expect_same_path(executed_draws(dir.file("trace.json")), planned_draws(p));
}

TEST(DobotClient, PauseStopsAtAStrokeEndEmergencyStopAtOnce) {
  test::TempDir dir;
  const Calibration c;
  const RobotProgram p = plan_program(test::wavy_strokes(InkStyle::NoutanThick, 3), c);
  test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                       {"--time-scale", "20", "--trace", dir.file("trace.json").string()});
  auto link = open_link(sim.port());
  DobotClient client(*link);
  client.connect(c);
  std::size_t done = 0;
  DrawListener pause_after_first;
  pause_after_first.stroke_finished = [&](std::size_t d) {
    if (!done) client.request_pause();
    done = d;
  };
  ASSERT_EQ(client.draw(p, c, pause_after_first), DrawOutcome::Paused);
  // Everything sent was executed, and it ended at a stroke's end: the brush is up.
  EXPECT_EQ(client.executed_index(), client.taken_index());
  ASSERT_GT(done, 0u);
  EXPECT_EQ(p.motions[done - 1].kind, MotionKind::Lift);
  EXPECT_LT(done, p.motions.size());
  // Resumed from there, the whole path is drawn once.
  const ResumedProgram rest = resume_program(p, done, client.position(), c);
  client.connect(c);
  ASSERT_EQ(client.draw(rest.program, c), DrawOutcome::Finished);
  // Emergency stop: the queue is force-stopped and cleared at once.
  DrawListener stop_soon;
  stop_soon.progress = [&](const DrawProgress& g) {
    if (g.motions_done >= 30) client.emergency_stop();
  };
  client.connect(c);
  ASSERT_EQ(client.draw(p, c, stop_soon), DrawOutcome::Stopped);
  EXPECT_EQ(client.taken_index(), client.executed_index());  // nothing left queued
  link.reset();
  ASSERT_EQ(sim.stop(), 0);
  const auto executed = executed_draws(dir.file("trace.json"));
  const auto planned = planned_draws(p);
  ASSERT_GE(executed.size(), planned.size());
  expect_same_path({executed.begin(), executed.begin() + static_cast<long>(planned.size())},
                   planned);
  EXPECT_LT(executed.size(), 2 * planned.size());  // the stopped run did not finish
}

namespace {

// The frames in `bytes` (whole frames, as the engine answers), each passed through `change`.
std::vector<std::uint8_t> reframe(const std::vector<std::uint8_t>& bytes,
                                  const std::function<void(Frame&)>& change) {
  FrameParser p;
  p.feed(bytes);
  std::vector<std::uint8_t> out;
  while (auto f = p.next()) {
    change(*f);
    const auto b = encode(*f);
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

}  // namespace

TEST(DobotClient, ADropped0x00InAParameterFrameIsCaughtByTheReadBackAndResent) {
  SimulatedDobot sim;
  test::EngineLink link(sim);
  // The first SetPTPCoordinateParams loses its first 0x00 param byte, and a 0x00 completes it (as
  // zero padding would): the device gets a frame of the right length and checksum, shifted.
  bool damaged = false;
  link.to_device = [&](std::vector<std::uint8_t> b) {
    if (!damaged && b.size() > 6 && b[3] == id::kPtpCoordinateParams && b[4] == kSet) {
      const auto zero = std::find(b.begin() + 5, b.end() - 1, 0x00);
      if (zero == b.end() - 1) return b;
      b.erase(zero);
      b.push_back(0x00);
      damaged = true;
    }
    return b;
  };
  Calibration c;
  c.travel_speed_mm_s = 150.0;  // 00 00 16 43: zeros to lose
  DobotClient client(link);
  ASSERT_TRUE(client.connect(c));
  ASSERT_TRUE(damaged);
  EXPECT_EQ(client.stats().readback_mismatches, 1u);
  // The device holds what was sent.
  FrameParser p;
  p.feed(sim.receive(encode(Frame{id::kPtpCoordinateParams, kGet, {}})));
  const auto held = p.next();
  ASSERT_TRUE(held);
  EXPECT_EQ(held->params,
            set_ptp_coordinate_params(150, 150, static_cast<float>(c.acceleration_mm_s2),
                                      static_cast<float>(c.acceleration_mm_s2), false)
                .params);
}

TEST(DobotClient, AForgedCurrentIndexIsRejectedAndNeverProvesAMotion) {
  SimulatedDobot sim;
  test::EngineLink link(sim);
  const Calibration c;
  const RobotProgram p = plan_program(test::wavy_strokes(InkStyle::NoutanThick, 3), c);
  // Every 7th current-index reply is forged with a valid checksum: alternately 9.2e18 (beyond
  // anything sent) and the last index taken (plausible, but not what the arm has executed).
  std::uint64_t last_taken = 0;
  int replies = 0, forged = 0;
  link.from_device = [&](std::vector<std::uint8_t> b) {
    return reframe(b, [&](Frame& f) {
      if (f.queued() && f.params.size() == 8) last_taken = Reader(f.params).u64();
      if (f.id != id::kQueueCurrentIndex || ++replies % 7) return;
      f.params = Params().u64(forged++ % 2 ? last_taken : 9'200'000'000'000'000'000ull).bytes;
    });
  };
  ClientOptions o;
  o.poll_ms = 1;
  DobotClient client(link, o);
  ASSERT_TRUE(client.connect(c));
  std::uint64_t base = 0;
  std::vector<std::uint64_t> last_frame;
  std::size_t claims = 0;
  DrawListener l;
  l.started = [&](std::uint64_t b, const std::vector<std::uint64_t>& f) {
    base = b;
    last_frame = f;
  };
  const auto check = [&](std::size_t done) {
    // Motion done − 1 is claimed executed: the simulated arm must have executed its last frame.
    ++claims;
    ASSERT_LE(base + last_frame[done - 1] + 1, sim.executed_index()) << "motion " << done - 1;
  };
  l.stroke_finished = check;
  l.progress = [&](const DrawProgress& g) { check(g.motions_done); };
  EXPECT_EQ(client.draw(p, c, l), DrawOutcome::Finished);
  EXPECT_GT(forged, 10);
  EXPECT_GT(client.stats().implausible, 0u);  // the impossible ones were refused outright
  EXPECT_GT(claims, 3u);
  EXPECT_EQ(sim.executed_index(), client.executed_index());
}

namespace {

// A pseudo-terminal whose other end answers every chunk it reads with `answer(chunk)`.
class FakeDevice {
 public:
  explicit FakeDevice(std::function<std::vector<std::uint8_t>(std::vector<std::uint8_t>)> answer)
      : answer_(std::move(answer)), thread_([this] {
          while (!stop_)
            if (auto b = pty_.read(10); !b.empty()) pty_.write(answer_(std::move(b)));
        }) {}
  ~FakeDevice() {
    stop_ = true;
    thread_.join();
  }
  const std::string& path() const { return pty_.slave_path(); }

 private:
  PseudoTerminal pty_;
  std::function<std::vector<std::uint8_t>(std::vector<std::uint8_t>)> answer_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// A refusal comes from the client's own reply timeouts, not from a wait without end; the bound
// only catches a hang and holds on a machine loaded many times over. How fast the refusal comes
// on a quiet machine is the benchmarks' business.
constexpr double kNoHangS = 60.0;

std::string connect_error(const std::string& path, double* seconds) {
  auto link = open_link(path);
  DobotClient client(*link);
  const auto start = std::chrono::steady_clock::now();
  try {
    client.connect(Calibration{});
  } catch (const Error& e) {
    *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(client.failure(), DrawFailure::Refused);
    return e.what();
  }
  return "connected";
}

}  // namespace

TEST(DobotClient, AnEchoingPortOrAnotherProtocolIsRefusedAsNotAMagician) {
  double s = 0.0;
  {
    FakeDevice echo([](std::vector<std::uint8_t> b) { return b; });
    const std::string e = connect_error(echo.path(), &s);
    EXPECT_EQ(e.find(echo.path() + " is not a Dobot Magician: it echoes"), 0u) << e;
    EXPECT_EQ(e.find("--resume"), std::string::npos) << e;
    EXPECT_LT(s, kNoHangS);
  }
  {
    FakeDevice modem([](std::vector<std::uint8_t>) {
      const std::string ok = "\r\nOK\r\n";
      return std::vector<std::uint8_t>(ok.begin(), ok.end());
    });
    const std::string e = connect_error(modem.path(), &s);
    EXPECT_EQ(e.find(modem.path() + " is not a Dobot Magician: it answers, but not"), 0u) << e;
    EXPECT_LT(s, kNoHangS);
  }
  {
    FakeDevice mute([](std::vector<std::uint8_t>) { return std::vector<std::uint8_t>{}; });
    const std::string e = connect_error(mute.path(), &s);
    EXPECT_EQ(e.find(mute.path() + " does not answer"), 0u) << e;
    EXPECT_LT(s, 5.0);
  }
}
