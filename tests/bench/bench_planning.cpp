// Stroke optimization and planning on the bunny's default painting (default view, 1024², the
// outside strokes picked by default, shipped simplifier): one SDM fit per iteration, cycling over
// the picked strokes (so the median is per stroke), and the whole robot program, plain and led for
// a brush lag.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "core/mesh/mesh_io.hpp"
#include "core/pipeline/paint_pipeline.hpp"
#include "core/planning/robot_program.hpp"

using namespace suiboku;

namespace {

const StrokeSet& bunny_painting() {
  static const StrokeSet set = [] {
    const Mesh m = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
    const Curvature c = compute_curvature(m);
    const Camera cam = orbit_camera(OrbitView{}, m.center, m.radius, m.V, 1024, 1024);
    const Simplifier net(std::filesystem::path(SUIBOKU_MODELS_DIR) / "simplifier.onnx");
    StrokeSet s = paint(m, c, cam, PaintOptions{}, &net).strokes;
    std::erase_if(s.strokes, [](const Stroke& k) { return !k.picked; });
    return s;
  }();
  return set;
}

void BM_StrokeFitPerStroke(benchmark::State& state) {
  const StrokeSet& set = bunny_painting();
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    const Stroke& s = set.strokes[i++ % set.strokes.size()];
    benchmark::DoNotOptimize(fit_stroke(s.shape, s.thickness).samples.data());
    points += s.shape.points.size();
  }
  state.counters["strokes"] = static_cast<double>(set.strokes.size());
  state.counters["points_per_stroke"] =
      static_cast<double>(points) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_StrokeFitPerStroke)->Unit(benchmark::kMillisecond);

void BM_PlanBunnyProgram(benchmark::State& state) {
  const Calibration c;
  for (auto _ : state) benchmark::DoNotOptimize(plan_program(bunny_painting(), c).motions.data());
  state.counters["strokes"] = static_cast<double>(bunny_painting().strokes.size());
}
BENCHMARK(BM_PlanBunnyProgram)->Unit(benchmark::kMillisecond);

// The same plan on a calibration with a brush lag, the handle led for it (lead_path:
// curvature, the steady lead, pivots at sharp turns; budget ≤ 2 × the plain plan).
void BM_PlanBunnyProgramLed(benchmark::State& state) {
  Calibration c;
  c.lag = {0.5, 0.3, 1.0};
  std::size_t pivots = 0;
  for (auto _ : state) {
    const RobotProgram p = plan_program(bunny_painting(), c);
    pivots = static_cast<std::size_t>(
        std::count_if(p.motions.begin(), p.motions.end(),
                      [](const Motion& m) { return m.action == MotionAction::Pivot; }));
    benchmark::DoNotOptimize(p.motions.data());
  }
  state.counters["pivot_moves"] = static_cast<double>(pivots);
}
BENCHMARK(BM_PlanBunnyProgramLed)->Unit(benchmark::kMillisecond);

}  // namespace
