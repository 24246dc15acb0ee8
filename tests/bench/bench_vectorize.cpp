// Vectorization of the bunny's simplified 1024² drawing (default view, shipped model): the whole
// of vectorize(), its parts, and what moving the μ slider costs once a Vectorization exists.
// OpenCV's own ximgproc::thinning is timed beside ours for the record
// (core/vectorize/thinning.hpp).
#include <benchmark/benchmark.h>

#include <opencv2/ximgproc.hpp>

#include "core/mesh/mesh_io.hpp"
#include "core/pipeline/paint_pipeline.hpp"
#include "core/vectorize/thinning.hpp"
#include "core/vectorize/vectorize.hpp"

using namespace suiboku;

namespace {

const cv::Mat& simplified_bunny() {
  static const cv::Mat image = [] {
    const Mesh m = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
    const Curvature c = compute_curvature(m);
    const Camera cam = orbit_camera(OrbitView{}, m.center, m.radius, m.V, 1024, 1024);
    const Simplifier net(std::filesystem::path(SUIBOKU_MODELS_DIR) / "simplifier.onnx");
    return net.simplify(rough_drawing(m, c, cam, LineOptions{}));
  }();
  return image;
}

void BM_Vectorize(benchmark::State& state) {
  const cv::Mat& img = simplified_bunny();
  std::size_t n = 0;
  for (auto _ : state) {
    const auto lines = vectorize(img);
    n = lines.size();
    benchmark::DoNotOptimize(lines.data());
  }
  state.counters["polylines"] = static_cast<double>(n);
}
BENCHMARK(BM_Vectorize)->Unit(benchmark::kMillisecond);

void BM_VectorizeSplitAtNewMu(benchmark::State& state) {
  const Vectorization v(simplified_bunny());
  float mu = 80.0f;
  for (auto _ : state) {
    benchmark::DoNotOptimize(v.split(mu).data());
    mu = mu >= 320.0f ? 80.0f : mu + 10.0f;
  }
}
BENCHMARK(BM_VectorizeSplitAtNewMu)->Unit(benchmark::kMicrosecond);

void BM_ThinningOurs(benchmark::State& state) {
  const cv::Mat ink = simplified_bunny() < 128;
  for (auto _ : state) benchmark::DoNotOptimize(thin_zhang_suen(ink).data);
}
BENCHMARK(BM_ThinningOurs)->Unit(benchmark::kMillisecond);

void BM_ThinningOpenCv(benchmark::State& state) {
  const cv::Mat ink = simplified_bunny() < 128;
  cv::Mat out;
  for (auto _ : state) {
    cv::ximgproc::thinning(ink, out, cv::ximgproc::THINNING_ZHANGSUEN);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_ThinningOpenCv)->Unit(benchmark::kMillisecond);

}  // namespace
