// Line-drawing benchmarks on the shipped bunny (bunny00, 75,408 faces), one thread.
//   suiboku_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "core/lines/lines.hpp"
#include "core/lines/raster.hpp"
#include "core/lines/visibility.hpp"
#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/view/depth_buffer.hpp"

using namespace suiboku;

namespace {

struct Bunny {
  Mesh mesh = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
  Curvature curv = compute_curvature(mesh);
  Camera camera = [this] {
    OrbitView view;
    view.azimuth_deg = 30.0;
    view.elevation_deg = 10.0;
    return orbit_camera(view, mesh.center, mesh.radius, mesh.V, 1024, 1024);
  }();
};
const Bunny& bunny() {
  static const Bunny b;
  return b;
}

LineOptions oc_sc_ar() {
  LineOptions o;
  o.types =
      LineTypeSet{}.add(LineType::Contour).add(LineType::Suggestive).add(LineType::ApparentRidge);
  return o;
}

// The whole load: file checks, assimp in its child process, build_mesh.
void BM_LoadMeshBunny(benchmark::State& state) {
  const auto path = std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply";
  for (auto _ : state) benchmark::DoNotOptimize(load_mesh(path));
}
BENCHMARK(BM_LoadMeshBunny)->Unit(benchmark::kMillisecond);

// build_mesh alone (clean, reorder, normals, areas, adjacency) on the bunny's vertices and faces.
void BM_BuildMeshBunny(benchmark::State& state) {
  const Mesh& m = bunny().mesh;
  for (auto _ : state) benchmark::DoNotOptimize(build_mesh(m.V, m.F, "bunny"));
}
BENCHMARK(BM_BuildMeshBunny)->Unit(benchmark::kMillisecond);

void BM_CurvaturePrecompute(benchmark::State& state) {
  const Mesh& m = bunny().mesh;
  for (auto _ : state) benchmark::DoNotOptimize(compute_curvature(m));
}
BENCHMARK(BM_CurvaturePrecompute)->Unit(benchmark::kMillisecond);

// OC + SC + AR for one view, chained and projected, no visibility.
void BM_ExtractOcScAr(benchmark::State& state) {
  const Bunny& b = bunny();
  const LineOptions opt = oc_sc_ar();
  LineWorkspace workspace;  // kept across views, as the GUI does
  std::size_t n = 0;
  for (auto _ : state) {
    LineSet lines = extract_lines(b.mesh, b.curv, b.camera, opt, workspace);
    n = lines.polylines.size();
    benchmark::DoNotOptimize(lines);
  }
  state.counters["polylines"] = static_cast<double>(n);
}
BENCHMARK(BM_ExtractOcScAr)->Unit(benchmark::kMillisecond);

// Depth buffer + hidden-line removal + raster of the visible lines at 1024².
void BM_VisibilityAndRaster1024(benchmark::State& state) {
  const Bunny& b = bunny();
  const LineSet lines = extract_lines(b.mesh, b.curv, b.camera, oc_sc_ar());
  DepthBuffer depth;  // reused across views
  for (auto _ : state) {
    rasterize_depth(b.mesh, b.camera, {}, depth);
    const LineSet visible = remove_hidden_lines(lines, b.camera, depth);
    benchmark::DoNotOptimize(render_lines(visible, 1024, 1024));
  }
}
BENCHMARK(BM_VisibilityAndRaster1024)->Unit(benchmark::kMillisecond);

void BM_DepthBuffer1024(benchmark::State& state) {
  const Bunny& b = bunny();
  DepthBuffer depth;
  for (auto _ : state) {
    rasterize_depth(b.mesh, b.camera, {}, depth);
    benchmark::DoNotOptimize(depth.nearness.data());
  }
}
BENCHMARK(BM_DepthBuffer1024)->Unit(benchmark::kMillisecond);

// The same with a fresh buffer every time (first view, or a caller that keeps nothing).
void BM_DepthBuffer1024Cold(benchmark::State& state) {
  const Bunny& b = bunny();
  for (auto _ : state) benchmark::DoNotOptimize(rasterize_depth(b.mesh, b.camera));
}
BENCHMARK(BM_DepthBuffer1024Cold)->Unit(benchmark::kMillisecond);

// Extraction with a fresh workspace every time.
void BM_ExtractOcScArCold(benchmark::State& state) {
  const Bunny& b = bunny();
  const LineOptions opt = oc_sc_ar();
  for (auto _ : state) benchmark::DoNotOptimize(extract_lines(b.mesh, b.curv, b.camera, opt));
}
BENCHMARK(BM_ExtractOcScArCold)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
