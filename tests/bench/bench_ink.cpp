// The live ink preview: re-rendering a 50-stroke painting at 1024² (the paper, 200 mm, at
// 130 dpi) with a warm InkRenderer, as the editor does on every edit; strokes from the bunny's
// default-view vectorization, all picked, the first 50, in every style in turn.
#include <benchmark/benchmark.h>

#include "core/ink/ink_painting.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/pipeline/paint_pipeline.hpp"

using namespace suiboku;

namespace {

const StrokeSet& bunny_strokes() {
  static const StrokeSet set = [] {
    const Mesh m = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
    const Curvature c = compute_curvature(m);
    const Camera cam = orbit_camera(OrbitView{}, m.center, m.radius, m.V, 1024, 1024);
    const Simplifier net(std::filesystem::path(SUIBOKU_MODELS_DIR) / "simplifier.onnx");
    PaintOptions o;
    o.pick = DefaultPick::All;
    StrokeSet s = paint(m, c, cam, o, &net).strokes;
    s.strokes.resize(std::min<std::size_t>(50, s.strokes.size()));
    for (std::size_t i = 0; i < s.strokes.size(); ++i)
      s.strokes[i].style.ink = static_cast<InkStyle>(i % 4);
    return s;
  }();
  return set;
}

PaintingOptions preview_options() {
  PaintingOptions o;
  o.dpi = 1024.0f / o.paper.width_mm * 25.4f;
  return o;
}

void BM_InkPreview50Strokes(benchmark::State& state) {
  const PaintingOptions o = preview_options();
  const InkRenderer renderer(o);
  const ImageToPaper to_paper = fit_image_to_paper(1024, 1024, o.paper);
  const std::vector<BrushStroke> strokes = brush_strokes(bunny_strokes(), to_paper);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(strokes).data);
  state.counters["strokes"] = static_cast<double>(strokes.size());
  state.counters["pixels"] = renderer.size().area();
}
BENCHMARK(BM_InkPreview50Strokes)->Unit(benchmark::kMillisecond);

// The same, with the brush strokes rebuilt from the StrokeSet each time (an edit changes them).
void BM_InkPreview50StrokesFromStrokeSet(benchmark::State& state) {
  const PaintingOptions o = preview_options();
  const InkRenderer renderer(o);
  const ImageToPaper to_paper = fit_image_to_paper(1024, 1024, o.paper);
  for (auto _ : state)
    benchmark::DoNotOptimize(renderer.render(brush_strokes(bunny_strokes(), to_paper)).data);
}
BENCHMARK(BM_InkPreview50StrokesFromStrokeSet)->Unit(benchmark::kMillisecond);

void BM_InkRendererSetup(benchmark::State& state) {
  const PaintingOptions o = preview_options();
  for (auto _ : state) benchmark::DoNotOptimize(InkRenderer(o).size());
}
BENCHMARK(BM_InkRendererSetup)->Unit(benchmark::kMillisecond);

}  // namespace
