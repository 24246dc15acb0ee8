// Queued commands per second through a pseudo-terminal: the client (flow control, acks by ID)
// streaming CP commands to dobot-sim running 10⁴× faster than real time, so the link and the two
// processes, not the simulated arm, set the pace. One iteration streams 256 commands.
#include <benchmark/benchmark.h>

#include "core/robot/calibration.hpp"
#include "dobot/client.hpp"
#include "tests/support/sim_process.hpp"

using namespace suiboku;

namespace {

void BM_QueuedCommandsThroughPty(benchmark::State& state) {
  test::SimProcess sim(SUIBOKU_DOBOT_SIM, {"--time-scale", "10000"});
  auto link = dobot::open_link(sim.port());
  dobot::ClientOptions o;
  o.max_in_flight = static_cast<int>(state.range(0));
  dobot::DobotClient client(*link, o);
  const Calibration c;
  client.connect(c);
  RobotProgram p;
  for (int k = 0; k < 256; ++k) {
    Motion m;
    m.kind = MotionKind::Draw;
    m.target = {220.0 + (k % 2), 0.0, -21.0};
    m.speed_mm_s = c.drawing_speed_mm_s;
    p.motions.push_back(m);
  }
  for (auto _ : state) client.draw(p, c);
  state.SetItemsProcessed(state.iterations() * 256);
  state.counters["commands_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * 256, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_QueuedCommandsThroughPty)
    ->Arg(16)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
