#include "core/simplify/training_pairs.hpp"

#include <gtest/gtest.h>

#include "core/lines/raster.hpp"
#include "core/lines/visibility.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/view/depth_buffer.hpp"
#include "tests/support/shapes.hpp"

using namespace suiboku;

TEST(TrainingPairs, InputIsThePipelinesDrawingAndTheTargetIsSparserAndOpaque) {
  const Mesh m = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
  const TrainingPairRenderer renderer(m);
  OrbitView view;
  view.azimuth_deg = 30.0;
  const Camera cam = orbit_camera(view, m.center, m.radius, m.V, 512, 512);
  const TrainingPair pair = renderer.render(cam);
  // By another route: the input is exactly what extraction + visibility + raster give.
  const Curvature c = compute_curvature(m);
  const cv::Mat expected = render_lines(
      remove_hidden_lines(extract_lines(m, c, cam), cam, rasterize_depth(m, cam)), 512, 512);
  EXPECT_EQ(cv::countNonZero(pair.input != expected), 0);
  // The target keeps fewer lines, drawn opaque: its dark pixels are black cores, not faded grey.
  const int input_ink = cv::countNonZero(pair.input < 128),
            target_ink = cv::countNonZero(pair.target < 128);
  EXPECT_GT(target_ink, 1000);
  EXPECT_LT(target_ink, input_ink);
  double darkest = 255.0;
  cv::minMaxLoc(pair.target, &darkest);
  EXPECT_EQ(darkest, 0.0);
}

TEST(TrainingPairs, RandomViewsStayInTheirRanges) {
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    const OrbitView v = random_training_view(rng);
    EXPECT_GE(v.azimuth_deg, 0.0);
    EXPECT_LT(v.azimuth_deg, 360.0);
    EXPECT_GE(v.elevation_deg, -20.0);
    EXPECT_LE(v.elevation_deg, 50.0);
    EXPECT_GE(v.distance_radii, 3.0);
    EXPECT_LE(v.distance_radii, 6.0);
  }
}

TEST(MeshSmoothing, RemovesNoiseAndKeepsTheShape) {
  const Mesh sphere = test::make_icosphere(3, 1.0f);
  RowMatrixX3f V = sphere.V;
  std::mt19937 rng(1);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  for (Eigen::Index i = 0; i < V.rows(); ++i) V.row(i) *= 1.0f + noise(rng);
  const Mesh noisy = build_mesh(V, sphere.F, "noisy sphere");
  const Mesh smooth = smooth_mesh(noisy);
  const auto spread = [](const Mesh& m) {
    const Eigen::VectorXf r = m.V.rowwise().norm();
    return std::sqrt((r.array() - r.mean()).square().mean());
  };
  EXPECT_LT(spread(smooth), 0.5f * spread(noisy));             // bumps flattened
  EXPECT_NEAR(smooth.V.rowwise().norm().mean(), 1.0f, 0.03f);  // Taubin: little shrinkage
  EXPECT_EQ(smooth.num_faces(), noisy.num_faces());
}
