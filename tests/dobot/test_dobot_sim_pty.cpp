// dobot-sim end to end over its pseudo-terminal: a client opens the printed port like a serial
// device, speaks the protocol, and the trace written at SIGTERM holds what was executed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "dobot/protocol.hpp"
#include "tests/support/sim_process.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku::dobot;

namespace {

class Port {
 public:
  explicit Port(const std::string& path) : fd_(open(path.c_str(), O_RDWR | O_NOCTTY)) {
    termios t{};
    tcgetattr(fd_, &t);
    cfmakeraw(&t);
    tcsetattr(fd_, TCSANOW, &t);
  }
  ~Port() { close(fd_); }
  bool ok() const { return fd_ >= 0; }
  // Sends a frame and waits up to a second for one reply.
  std::optional<Frame> request(const Frame& f) {
    const auto b = encode(f);
    if (write(fd_, b.data(), b.size()) != static_cast<ssize_t>(b.size())) return std::nullopt;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (std::chrono::steady_clock::now() < deadline) {
      if (auto r = parser_.next()) return r;
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 20) > 0) {
        std::uint8_t buf[512];
        const ssize_t n = read(fd_, buf, sizeof buf);
        if (n > 0) parser_.feed(std::span(buf, static_cast<std::size_t>(n)));
      }
    }
    return parser_.next();
  }

 private:
  int fd_;
  FrameParser parser_;
};

}  // namespace

TEST(DobotSim, SpeaksTheProtocolOverAPtyAndTracesWhatItExecuted) {
  suiboku::test::TempDir dir;
  const auto trace = dir.file("trace.json");
  suiboku::test::SimProcess sim(SUIBOKU_DOBOT_SIM,
                                {"--time-scale", "50", "--trace", trace.string()});
  ASSERT_EQ(sim.port().rfind("/dev/pts/", 0), 0u) << sim.port();
  {
    Port port(sim.port());
    ASSERT_TRUE(port.ok());
    const auto version = port.request(get_device_version());
    ASSERT_TRUE(version);
    EXPECT_EQ(version->params.size(), 3u);
    ASSERT_TRUE(port.request(set_end_effector_params(59.7f, 0, 0, false)));
    ASSERT_TRUE(port.request(queue_clear()));
    std::uint64_t last = 0;
    for (int k = 0; k < 6; ++k) {
      const auto r = port.request(
          set_ptp_cmd(PtpMode::MovlXyz, 220.0f + 5.0f * static_cast<float>(k), 10, -10, 0));
      ASSERT_TRUE(r);
      last = decode_queued_index(*r);
    }
    EXPECT_EQ(last, 6u);
    ASSERT_TRUE(port.request(queue_start()));
    std::uint64_t executed = 0;
    for (int tries = 0; tries < 200 && executed < last; ++tries) {
      const auto r = port.request(get_queue_current_index());
      ASSERT_TRUE(r);
      executed = decode_queued_index(*r);
      usleep(10000);
    }
    EXPECT_EQ(executed, last);
    const auto pose = port.request(get_pose());
    ASSERT_TRUE(pose);
    EXPECT_NEAR(decode_pose(*pose).x, 245.0f, 1e-2);
  }
  EXPECT_EQ(sim.stop(), 0);
  const auto j = nlohmann::json::parse(suiboku::test::read_text(trace));
  ASSERT_EQ(j["commands"].size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(j["commands"][k]["index"], k + 1);
    EXPECT_TRUE(j["commands"][k]["moved"].get<bool>());
    EXPECT_NEAR(j["commands"][k]["to"][0].get<double>(), 220.0 + 5.0 * static_cast<double>(k),
                1e-3);
  }
}

TEST(DobotSim, BadOptionsAreClearErrorsNamingTheFlagOrFile) {
  suiboku::test::TempDir dir;
  const std::string bad_cal = dir.write("cal.json", R"({"suiboku_calibration": 1})").string();
  struct Case {
    std::string args;
    int status;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"--time-scale fast", 2, "--time-scale: 'fast' must be a number in"},
      {"--corrupt-rate 2", 2, "--corrupt-rate: '2' must be a number in"},
      {"--reply-delay 5:1", 2, "--reply-delay: MAX_MS must not be below MIN_MS"},
      {"--queue-full maybe", 2, "--queue-full: 'maybe' must be no-ack or ack-drop"},
      {"--time-scale", 2, "--time-scale needs a value"},
      {"--teleport", 2, "unknown option --teleport"},
      {"--calibration " + dir.file("none.json").string(), 1, "none.json: no such file"},
      {"--calibration " + bad_cal, 1, "cal.json"},
  };
  for (const Case& c : cases) {
    const std::string cmd = std::string(SUIBOKU_DOBOT_SIM) + " " + c.args + " 2>&1";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string out;
    char buf[512];
    while (const std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
    const int st = ::pclose(pipe);
    EXPECT_EQ(WIFEXITED(st) ? WEXITSTATUS(st) : -1, c.status) << c.args << "\n" << out;
    EXPECT_NE(out.find(c.message), std::string::npos) << c.args << "\n" << out;
  }
}
