// dobot-mitm --device PATH [--link PATH] [--drop-rate P] [--flip-rate P] [--gap BYTES]
//   [--hold-share S] [--hold-max-ms MS] [--seed N]
// A man-in-the-middle on the serial link, independent of dobot-sim's own fault options: it opens a
// pseudo-terminal for the client (its path printed, or `--link` made a symlink to it) and forwards
// every byte to the device's port (dobot-sim's pty) and back, damaging them on the way, seeded:
//   - each byte, in each direction, is dropped with probability P (--drop-rate) or has one bit, or
//     two adjacent bits of it, flipped with probability P (--flip-rate);
//   - faults are at least --gap bytes apart in one direction (default 32, more than the longest
//     frame: two faults in one frame can cancel in the protocol's 8-bit sum, which no client can
//     detect — docs/dobot-protocol.md; --gap 0 makes them independent);
//   - a share S of the chunks the device sends (--hold-share, default 0.3) is held back a uniform
//     0 … MS ms (--hold-max-ms, default 50), still in order.
// On SIGINT / SIGTERM it prints what it did on stderr. The client's side stays open between
// clients, so `draw --resume` reconnects to the same path.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>

#include "core/base/error.hpp"
#include "dobot/pty.hpp"
#include "dobot/transport.hpp"

namespace {

std::atomic<bool> stop{false};
void on_signal(int) {
  stop = true;
}

struct Faults {
  double drop = 0.0, flip = 0.0, hold_share = 0.3, hold_max_ms = 50.0;
  std::size_t gap = 32;
  std::uint64_t seed = 1;
};

// One direction of the wire.
class Damage {
 public:
  Damage(const Faults& f, std::uint64_t seed) : f_(f), rng_(seed) {}
  std::vector<std::uint8_t> pass(std::span<const std::uint8_t> bytes) {
    std::vector<std::uint8_t> out;
    for (std::uint8_t b : bytes) {
      ++bytes_;
      const double u = uniform_(rng_);
      if (++clean_ > f_.gap && u < f_.drop) {
        ++dropped_, clean_ = 0;
        continue;
      }
      if (clean_ > f_.gap && u < f_.drop + f_.flip) {
        const int bit = static_cast<int>(rng_() % 8);
        const bool adjacent = bit < 7 && (rng_() & 1);
        b = static_cast<std::uint8_t>(b ^ ((adjacent ? 3 : 1) << bit));
        ++(adjacent ? flipped2_ : flipped1_), clean_ = 0;
      }
      out.push_back(b);
    }
    return out;
  }
  std::string summary() const {
    return std::to_string(bytes_) + " bytes, " + std::to_string(dropped_) + " dropped, " +
           std::to_string(flipped1_) + " with one bit flipped, " + std::to_string(flipped2_) +
           " with two adjacent bits flipped";
  }

 private:
  Faults f_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::size_t clean_ = 1u << 20;
  std::uint64_t bytes_ = 0, dropped_ = 0, flipped1_ = 0, flipped2_ = 0;
};

[[noreturn]] void usage(const std::string& message) {
  std::cerr << "dobot-mitm: " << message
            << "\nusage: dobot-mitm --device PATH [--link PATH] [--drop-rate P] [--flip-rate P]"
               " [--gap BYTES] [--hold-share S] [--hold-max-ms MS] [--seed N]\n";
  std::exit(2);
}

double number(const std::string& flag, const char* text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (!end || *end || !(v >= lo && v <= hi))
    usage(flag + ": '" + text + "' must be a number in [" + std::to_string(lo) + ", " +
          std::to_string(hi) + "]");
  return v;
}

void forward(suiboku::dobot::PseudoTerminal& client, suiboku::dobot::Link& device, const Faults& f,
             const std::string& link) {
  using Clock = std::chrono::steady_clock;
  Damage to_device(f, f.seed * 2 + 1), to_client(f, f.seed * 2 + 2);
  std::mt19937_64 rng(f.seed * 2 + 3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  struct Held {
    Clock::time_point at;
    std::vector<std::uint8_t> bytes;
  };
  std::deque<Held> held;
  while (!stop) {
    if (const auto b = client.read(0); !b.empty()) device.write(to_device.pass(b));
    if (const auto b = device.read(1); !b.empty()) {
      auto at = Clock::now();
      if (uniform(rng) < f.hold_share)
        at += std::chrono::microseconds(static_cast<long>(uniform(rng) * f.hold_max_ms * 1000));
      if (!held.empty()) at = std::max(at, held.back().at);  // in order
      held.push_back({at, to_client.pass(b)});
    }
    while (!held.empty() && held.front().at <= Clock::now()) {
      client.write(held.front().bytes);
      held.pop_front();
    }
  }
  std::cerr << "dobot-mitm: to the device " << to_device.summary() << "; to the client "
            << to_client.summary() << "\n";
  if (!link.empty()) std::filesystem::remove(link);
}

}  // namespace

int main(int argc, char** argv) {
  Faults f;
  std::string device_path, link;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(a + " needs a value");
    const char* v = argv[++i];
    if (a == "--device")
      device_path = v;
    else if (a == "--link")
      link = v;
    else if (a == "--drop-rate")
      f.drop = number(a, v, 0.0, 0.5);
    else if (a == "--flip-rate")
      f.flip = number(a, v, 0.0, 0.5);
    else if (a == "--gap")
      f.gap = static_cast<std::size_t>(number(a, v, 0, 1e6));
    else if (a == "--hold-share")
      f.hold_share = number(a, v, 0.0, 1.0);
    else if (a == "--hold-max-ms")
      f.hold_max_ms = number(a, v, 0.0, 60000.0);
    else if (a == "--seed")
      f.seed = static_cast<std::uint64_t>(number(a, v, 0, 1e15));
    else
      usage("unknown option " + a);
  }
  if (device_path.empty()) usage("--device is required");
  try {
    const auto device = suiboku::dobot::open_link(device_path);
    suiboku::dobot::PseudoTerminal client;
    if (!link.empty()) {
      std::error_code ec;
      std::filesystem::remove(link, ec);
      std::filesystem::create_symlink(client.slave_path(), link);
    }
    std::cout << (link.empty() ? client.slave_path() : link) << std::endl;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    forward(client, *device, f, link);
  } catch (const std::exception& e) {
    std::cerr << "dobot-mitm: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
