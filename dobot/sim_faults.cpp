#include "dobot/sim_faults.hpp"

#include <algorithm>

namespace suiboku::dobot {

FaultyWire::FaultyWire(const WireFaults& f) : f_(f), rng_(f.seed) {}

std::vector<std::uint8_t> FaultyWire::damage(std::span<const std::uint8_t> bytes,
                                             std::size_t& clean) {
  std::vector<std::uint8_t> out;
  out.reserve(bytes.size());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> bit(0, 7);
  for (std::uint8_t b : bytes) {
    if (f_.drop_rate > 0.0 && u(rng_) < f_.drop_rate) {
      ++dropped_;
      continue;
    }
    if (f_.corrupt_rate > 0.0 && u(rng_) < f_.corrupt_rate && clean >= f_.corrupt_min_gap) {
      b = static_cast<std::uint8_t>(b ^ (1u << bit(rng_)));
      ++corrupted_;
      clean = 0;
    } else {
      ++clean;
    }
    out.push_back(b);
  }
  return out;
}

std::vector<std::uint8_t> FaultyWire::to_device(std::span<const std::uint8_t> bytes) {
  return damage(bytes, clean_in_);
}

void FaultyWire::from_device(std::span<const std::uint8_t> reply, double now_s) {
  if (reply.empty()) return;
  std::uniform_real_distribution<double> delay(
      f_.reply_delay_min_ms, std::max(f_.reply_delay_min_ms, f_.reply_delay_max_ms));
  double at = now_s + delay(rng_) / 1000.0;
  if (!pending_.empty()) at = std::max(at, pending_.back().at_s);  // in order
  pending_.push_back({at, damage(reply, clean_out_)});
}

std::vector<std::uint8_t> FaultyWire::due(double now_s) {
  std::vector<std::uint8_t> out;
  while (!pending_.empty() && pending_.front().at_s <= now_s) {
    out.insert(out.end(), pending_.front().bytes.begin(), pending_.front().bytes.end());
    pending_.pop_front();
  }
  return out;
}

double FaultyWire::next_due_in(double now_s) const {
  return pending_.empty() ? 1e9 : std::max(0.0, pending_.front().at_s - now_s);
}

}  // namespace suiboku::dobot
