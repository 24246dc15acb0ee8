// A Link to a SimulatedDobot in this process (no pseudo-terminal): each read advances the
// simulated arm by `step_s`, and hooks may damage or forge the bytes each way, so a test can
// check the client's claims against the simulated arm's truth at any instant.
#pragma once

#include <chrono>
#include <functional>
#include <thread>

#include "dobot/sim_engine.hpp"
#include "dobot/transport.hpp"

namespace suiboku::test {

class EngineLink final : public dobot::Link {
 public:
  using Hook = std::function<std::vector<std::uint8_t>(std::vector<std::uint8_t>)>;
  explicit EngineLink(dobot::SimulatedDobot& sim, double step_s = 0.05)
      : sim_(sim), step_s_(step_s) {}
  void write(std::span<const std::uint8_t> bytes) override {
    std::vector<std::uint8_t> b(bytes.begin(), bytes.end());
    if (to_device) b = to_device(std::move(b));
    const auto r = sim_.receive(b);
    pending_.insert(pending_.end(), r.begin(), r.end());
  }
  std::vector<std::uint8_t> read(int timeout_ms) override {
    sim_.advance(step_s_);
    if (pending_.empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(std::min(timeout_ms, 1)));
      return {};
    }
    std::vector<std::uint8_t> out;
    out.swap(pending_);
    return from_device ? from_device(std::move(out)) : out;
  }
  std::string name() const override { return "engine"; }
  Hook to_device, from_device;

 private:
  dobot::SimulatedDobot& sim_;
  double step_s_;
  std::vector<std::uint8_t> pending_;
};

}  // namespace suiboku::test
