// Faults between the simulated Dobot and its link, to test clients against what a real cable and
// controller do (docs/dobot-magician.md): bytes dropped or corrupted in either
// direction at given rates, replies delayed by a random time in [min, max] — still in order, as
// the controller answers frames one after the other — so a reply can come after the client has
// given up on it. Bit errors are isolated (corrupt_min_gap), as on a noisy line. Disconnects and
// alarms are the simulator's (app/dobot_sim, SimOptions). Deterministic for a seed.
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <span>
#include <vector>

namespace suiboku::dobot {

struct WireFaults {
  double drop_rate = 0.0;     // per byte, each direction
  double corrupt_rate = 0.0;  // per byte, each direction: one bit flipped
  // Bit errors are isolated: at least this many clean bytes between two in one direction. Two
  // flips of one bit position in opposite senses within a frame leave the protocol's 8-bit
  // additive checksum unchanged — a corruption no client can detect — so the default keeps
  // errors further apart than the longest frame the project sends (23 bytes). 0: independent.
  std::size_t corrupt_min_gap = 32;
  double reply_delay_min_ms = 0.0, reply_delay_max_ms = 0.0;
  std::uint64_t seed = 1;
  bool any() const { return drop_rate > 0.0 || corrupt_rate > 0.0 || reply_delay_max_ms > 0.0; }
};

class FaultyWire {
 public:
  explicit FaultyWire(const WireFaults& faults = {});
  // Client → device.
  std::vector<std::uint8_t> to_device(std::span<const std::uint8_t> bytes);
  // Device → client: a reply made at `now_s`; its bytes come out of due() once their time comes.
  void from_device(std::span<const std::uint8_t> reply, double now_s);
  std::vector<std::uint8_t> due(double now_s);
  // Seconds until the next reply is due (a large number when none waits).
  double next_due_in(double now_s) const;
  std::uint64_t dropped() const { return dropped_; }
  std::uint64_t corrupted() const { return corrupted_; }

 private:
  std::vector<std::uint8_t> damage(std::span<const std::uint8_t> bytes, std::size_t& clean);
  WireFaults f_;
  std::mt19937_64 rng_;
  struct Pending {
    double at_s;
    std::vector<std::uint8_t> bytes;
  };
  std::deque<Pending> pending_;
  std::uint64_t dropped_ = 0, corrupted_ = 0;
  std::size_t clean_in_ = 1u << 20, clean_out_ = 1u << 20;  // bytes since the last bit error
};

}  // namespace suiboku::dobot
