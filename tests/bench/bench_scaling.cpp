// Scaling benchmarks: load, curvature, extraction per view and visibility at 1024²
// on meshes from 10⁴ to 2×10⁶ faces (tests/bench/scaling_meshes.hpp), one size at a time so
// that only one big mesh is in memory. Names: BM_<stage>/<size>. Time is wall time; CPU time is
// the whole process's (all threads), which on a busy 2-core machine is the steadier figure.
//   suiboku_scaling_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
//   SUIBOKU_SCALING_SIZES="bunny 1M" limits the sizes.
#include <benchmark/benchmark.h>

#include <utility>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>

#include "core/lines/lines.hpp"
#include "core/lines/raster.hpp"
#include "core/lines/visibility.hpp"
#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/view/depth_buffer.hpp"
#include "tests/bench/scaling_meshes.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

namespace {

// The mesh of one size with its curvature, a view, its lines and the PLY it was written to.
struct Scene {
  std::string name;
  Mesh mesh;
  Curvature curv;
  Camera camera;
  LineSet lines;
  test::TempDir dir;
  std::filesystem::path ply;
};

LineOptions oc_sc_ar() {
  LineOptions o;
  o.types =
      LineTypeSet{}.add(LineType::Contour).add(LineType::Suggestive).add(LineType::ApparentRidge);
  return o;
}

// The bunny benchmarks' view (bench_lines.cpp): azimuth 30°, elevation 10°, 1024².
Camera bench_camera(const Mesh& mesh) {
  OrbitView view;
  view.azimuth_deg = 30.0;
  view.elevation_deg = 10.0;
  return orbit_camera(view, mesh.center, mesh.radius, mesh.V, 1024, 1024);
}

const Scene& scene(const std::string& name) {
  static std::unique_ptr<Scene> current;
  if (!current || current->name != name) {
    current.reset();  // free the previous size first
    auto s = std::make_unique<Scene>();
    s->name = name;
    s->mesh = bench::make_scaling_mesh(bench::scaling_size(name));
    s->curv = compute_curvature(s->mesh);
    s->camera = bench_camera(s->mesh);
    s->lines = extract_lines(s->mesh, s->curv, s->camera, oc_sc_ar());
    s->ply = s->dir.file(name + ".ply");
    save_mesh_ply(s->mesh, s->ply);
    current = std::move(s);
  }
  return *current;
}

void set_faces(benchmark::State& state, const Scene& s) {
  state.counters["faces"] = s.mesh.num_faces();
  state.counters["vertices"] = s.mesh.num_vertices();
}

void BM_Load(benchmark::State& state, const std::string& name) {
  const Scene& s = scene(name);
  for (auto _ : state) benchmark::DoNotOptimize(load_mesh(s.ply));
  set_faces(state, s);
}

void BM_Curvature(benchmark::State& state, const std::string& name) {
  const Scene& s = scene(name);
  for (auto _ : state) benchmark::DoNotOptimize(compute_curvature(s.mesh));
  set_faces(state, s);
}

// OC + SC + AR for one view, chained and projected, warm workspace (as bench_lines.cpp).
void BM_Extract(benchmark::State& state, const std::string& name) {
  const Scene& s = scene(name);
  const LineOptions opt = oc_sc_ar();
  LineWorkspace workspace;
  std::size_t n = 0;
  for (auto _ : state) {
    LineSet lines = extract_lines(s.mesh, s.curv, s.camera, opt, workspace);
    n = lines.polylines.size();
    benchmark::DoNotOptimize(lines);
  }
  set_faces(state, s);
  state.counters["polylines"] = static_cast<double>(n);
}

// Depth buffer + hidden-line removal + raster of the visible lines at 1024² (as bench_lines.cpp).
void BM_Visibility(benchmark::State& state, const std::string& name) {
  const Scene& s = scene(name);
  DepthBuffer depth;
  for (auto _ : state) {
    rasterize_depth(s.mesh, s.camera, {}, depth);
    const LineSet visible = remove_hidden_lines(s.lines, s.camera, depth);
    benchmark::DoNotOptimize(render_lines(visible, 1024, 1024));
  }
  set_faces(state, s);
}

std::vector<std::string> chosen_sizes() {
  std::vector<std::string> names;
  if (const char* env = std::getenv("SUIBOKU_SCALING_SIZES")) {
    std::istringstream in(env);
    for (std::string n; in >> n;) names.push_back(bench::scaling_size(n).name);
  } else {
    for (const auto& s : bench::scaling_sizes()) names.push_back(s.name);
  }
  return names;
}

}  // namespace

int main(int argc, char** argv) {
  // Size-major, so that each mesh is made once.
  using Stage = void (*)(benchmark::State&, const std::string&);
  const std::pair<const char*, Stage> stages[] = {{"BM_Load/", BM_Load},
                                                  {"BM_Curvature/", BM_Curvature},
                                                  {"BM_Extract/", BM_Extract},
                                                  {"BM_Visibility/", BM_Visibility}};
  for (const std::string& name : chosen_sizes())
    for (const auto& [prefix, stage] : stages)
      benchmark::RegisterBenchmark((prefix + name).c_str(), stage, name)
          ->Unit(benchmark::kMillisecond)
          ->MeasureProcessCPUTime()
          ->UseRealTime();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
