#include "core/pipeline/extraction.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/io/file_hash.hpp"
#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/view/silhouette.hpp"

using namespace suiboku;

namespace {

const char* const kBunny = SUIBOKU_MODELS_DIR "/bunny.ply";

ExtractRequest small_request() {
  ExtractRequest r;
  r.mesh_path = kBunny;
  OrbitView v;
  v.azimuth_deg = 20.0;
  r.view.orbit = v;
  r.view.width = r.view.height = 256;
  r.options.simplifier = SimplifierMode::None;  // fast; the neural path is the GUI / CLI test's
  r.painting.seed = 7;
  return r;
}

}  // namespace

TEST(Extraction, EqualsTheStagesRunOneByOne) {
  const ExtractRequest r = small_request();
  const std::optional<Extraction> e = extract(r);
  ASSERT_TRUE(e);
  // The same stages by hand, from the mesh file.
  const Mesh mesh = load_mesh(kBunny);
  const Curvature curv = compute_curvature(mesh);
  const Camera camera = orbit_camera(*r.view.orbit, mesh.center, mesh.radius, mesh.V, 256, 256);
  const cv::Mat rough = rough_drawing(mesh, curv, camera, r.options.lines);
  const cv::Mat binary = rough >= 128;
  // The painter's lines of the vectorization, and their strokes (core/pipeline/paint_pipeline.hpp).
  PaintOptions o = r.options;
  o.paper = r.painting.paper;
  const float mm_per_px = paper_mm_per_px(camera, o.paper);
  const RegionPolylines lines =
      painter_polylines(Vectorization(binary, o.vectorize), o.vectorize.mu,
                        silhouette_mask(mesh, camera), mm_per_px, o);
  const std::vector<Polyline2D>& polylines = lines.polylines;
  const std::vector<Region>& regions = lines.regions;
  const StrokeSet strokes = painter_strokes(lines, rough, mm_per_px, o);

  const Project& p = e->project;
  EXPECT_EQ(p.camera.world_to_camera, camera.world_to_camera);
  EXPECT_EQ(p.camera.focal_px, camera.focal_px);
  EXPECT_EQ(p.polylines, polylines);
  EXPECT_EQ(e->regions, regions);
  EXPECT_TRUE(p.strokes == strokes);
  EXPECT_EQ(cv::countNonZero(e->layers.rough != rough), 0);
  EXPECT_EQ(p.mesh_sha256, sha256_file(kBunny));
  EXPECT_EQ(p.mesh_path, std::filesystem::path(kBunny));
  ASSERT_TRUE(p.orbit);
  EXPECT_EQ(p.orbit->azimuth_deg, 20.0);
  EXPECT_EQ(p.simplifier_model, "");  // no model was used
  EXPECT_EQ(p.painting.seed, 7u);
  EXPECT_FALSE(e->layers.shaded.empty());
  ASSERT_TRUE(e->layers.mesh);
  EXPECT_EQ(e->layers.mesh->F.rows(), mesh.F.rows());
  ASSERT_TRUE(e->vectorization);
  EXPECT_EQ(e->vectorization->split(r.options.vectorize.mu),
            vectorize(binary, r.options.vectorize));
}

TEST(Extraction, ReportsEachStageAndStopsWhenCancelled) {
  std::vector<std::string> stages;
  std::vector<int> percents;
  StageHooks hooks;
  hooks.progress = [&](int percent, const char* stage) {
    percents.push_back(percent);
    stages.emplace_back(stage);
  };
  hooks.cancelled = [&] { return stages.back() == "silhouette"; };
  EXPECT_FALSE(extract(small_request(), hooks));
  EXPECT_EQ(stages, (std::vector<std::string>{"loading the mesh", "curvature", "shading", "lines",
                                              "simplifier", "silhouette"}));
  EXPECT_TRUE(std::is_sorted(percents.begin(), percents.end()));

  stages.clear();
  hooks.cancelled = {};
  ExtractRequest r = small_request();
  r.shade = false;
  const auto e = extract(r, hooks);
  ASSERT_TRUE(e);
  EXPECT_TRUE(e->layers.shaded.empty());
  EXPECT_EQ(stages.back(), "done");
  EXPECT_EQ(std::count(stages.begin(), stages.end(), "shading"), 0);
}

TEST(Extraction, AMissingModelFailsBeforeTheMeshIsRead) {
  ExtractRequest r = small_request();
  r.options.simplifier = SimplifierMode::Neural;
  r.model_path = "/nonexistent/simplifier.onnx";
  int calls = 0;
  StageHooks hooks;
  hooks.progress = [&](int, const char*) { ++calls; };
  try {
    extract(r, hooks);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/simplifier.onnx"), std::string::npos);
  }
  EXPECT_EQ(calls, 0);
}

TEST(Extraction, AMissingMeshIsAnErrorNamingIt) {
  ExtractRequest r = small_request();
  r.mesh_path = "/nonexistent/mesh.ply";
  try {
    extract(r);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/mesh.ply"), std::string::npos);
  }
}
