// Simplifier inference through OpenCV DNN on the shipped model, on the bunny's rough drawing.
// "First" is the first forward of a fresh Net at that size (buffer allocation included),
// "Steady" every later one. OpenCV uses all cores (2 here).
#include <benchmark/benchmark.h>

#include "core/base/huge_page_allocator.hpp"
#include "core/lines/lines.hpp"
#include "core/lines/raster.hpp"
#include "core/lines/visibility.hpp"
#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/simplify/simplifier.hpp"

using namespace suiboku;

namespace {

cv::Mat bunny_drawing(int size) {
  const Mesh m = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
  const Curvature c = compute_curvature(m);
  OrbitView view;
  view.azimuth_deg = 30.0;
  view.elevation_deg = 10.0;
  const Camera cam = orbit_camera(view, m.center, m.radius, m.V, size, size);
  return render_lines(extract_visible_lines(m, c, cam), size, size);
}

const std::filesystem::path kModel = std::filesystem::path(SUIBOKU_MODELS_DIR) / "simplifier.onnx";

void BM_SimplifierSteady(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const cv::Mat img = bunny_drawing(size);
  const Simplifier net(kModel);
  benchmark::DoNotOptimize(net.run(img));  // warm: buffers for this size
  for (auto _ : state) benchmark::DoNotOptimize(net.run(img));
}
BENCHMARK(BM_SimplifierSteady)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();

// Arg 1: big buffers on huge pages (as the app mains run it) or OpenCV's own allocator.
void BM_SimplifierFirst(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const cv::Mat img = bunny_drawing(size);
  use_huge_pages_for_large_mats(state.range(1) != 0);
  for (auto _ : state) {
    state.PauseTiming();
    const Simplifier net(kModel);
    state.ResumeTiming();
    benchmark::DoNotOptimize(net.run(img));
  }
  use_huge_pages_for_large_mats(false);
}
BENCHMARK(BM_SimplifierFirst)
    ->ArgNames({"size", "huge_pages"})
    ->ArgsProduct({{512, 1024}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);

}  // namespace
