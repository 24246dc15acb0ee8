// The painter's strokes on the bunny (shipped model, default view, 1024², the shipped
// simplifier): the whole `paint` pipeline as `suiboku-cli paint` runs it, the joining of the
// split pieces and the automatic selection of strokes at three details (its budget: 20 ms).
#include <benchmark/benchmark.h>

#include <memory>

#include "core/mesh/mesh_io.hpp"
#include "core/pipeline/paint_pipeline.hpp"
#include "core/strokes/stroke_selection.hpp"

using namespace suiboku;

namespace {

struct Bunny {
  Mesh mesh;
  Curvature curv;
  Camera camera;
  std::unique_ptr<Simplifier> simplifier;
  PaintResult result;
};

const Bunny& bunny() {
  static const Bunny b = [] {
    Bunny x;
    x.mesh = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
    x.curv = compute_curvature(x.mesh);
    OrbitView view;
    view.up = guess_up_axis(x.mesh);
    x.camera = orbit_camera(view, x.mesh.center, x.mesh.radius, x.mesh.V, 1024, 1024);
    x.simplifier =
        std::make_unique<Simplifier>(std::filesystem::path(SUIBOKU_MODELS_DIR) / "simplifier.onnx");
    x.result = paint(x.mesh, x.curv, x.camera, PaintOptions{}, x.simplifier.get());
    return x;
  }();
  return b;
}

void BM_PaintBunny(benchmark::State& state) {
  const Bunny& b = bunny();
  for (auto _ : state) {
    // What `paint` does after loading: curvature, lines, simplifier, vectorize, strokes.
    const Curvature c = compute_curvature(b.mesh);
    benchmark::DoNotOptimize(paint(b.mesh, c, b.camera, PaintOptions{}, b.simplifier.get()));
  }
}
BENCHMARK(BM_PaintBunny)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

void BM_PainterPolylinesBunny(benchmark::State& state) {
  const Bunny& b = bunny();
  const PaintOptions o;
  const Vectorization v(b.result.simplified, o.vectorize);
  const float mm_per_px = paper_mm_per_px(b.camera, o.paper);
  for (auto _ : state)
    benchmark::DoNotOptimize(painter_polylines(v, o.vectorize.mu, b.result.mask, mm_per_px, o));
}
BENCHMARK(BM_PainterPolylinesBunny)->Unit(benchmark::kMillisecond);

void BM_SelectStrokesBunny(benchmark::State& state) {
  const Bunny& b = bunny();
  SelectionOptions o;
  o.detail = static_cast<float>(state.range(0)) / 100.0f;
  const float mm_per_px = paper_mm_per_px(b.camera, PaintOptions{}.paper);
  StrokeSet set = b.result.strokes;
  for (auto _ : state) {
    select_strokes(set, mm_per_px, o);
    benchmark::DoNotOptimize(set.strokes.data());
  }
  state.counters["strokes"] = static_cast<double>(set.strokes.size());
  state.counters["picked"] = static_cast<double>(set.num_picked());
}
BENCHMARK(BM_SelectStrokesBunny)->Arg(0)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace
