#include "core/pipeline/view_session.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "core/base/error.hpp"
#include "core/io/file_hash.hpp"
#include "core/io/isolated_call.hpp"
#include "core/lines/visibility.hpp"
#include "core/mesh/mesh_io.hpp"

using namespace suiboku;

namespace {

const std::filesystem::path kModels = SUIBOKU_MODELS_DIR;
const std::filesystem::path kBunny = kModels / "bunny.ply";
const std::filesystem::path kModel = kModels / "simplifier.onnx";

ExtractRequest request(const std::filesystem::path& mesh, SimplifierMode mode, int px) {
  ExtractRequest r;
  r.mesh_path = mesh;
  OrbitView v;
  v.azimuth_deg = 35.0;
  v.elevation_deg = 10.0;
  r.view.orbit = v;
  r.view.zoom = 1.2;
  r.view.width = r.view.height = px;
  r.options.simplifier = mode;
  r.model_path = kModel;
  r.painting.seed = 3;
  return r;
}

std::shared_ptr<const Mesh> load(const std::filesystem::path& p) {
  return std::make_shared<const Mesh>(load_mesh(p));
}

void expect_same(const Extraction& a, const Extraction& b) {
  EXPECT_EQ(a.project.mesh_path, b.project.mesh_path);
  EXPECT_EQ(a.project.mesh_sha256, b.project.mesh_sha256);
  EXPECT_EQ(a.project.simplifier_model, b.project.simplifier_model);
  EXPECT_EQ(a.project.camera.world_to_camera, b.project.camera.world_to_camera);
  EXPECT_EQ(a.project.camera.focal_px, b.project.camera.focal_px);
  ASSERT_TRUE(a.project.orbit && b.project.orbit);
  EXPECT_EQ(a.project.orbit->azimuth_deg, b.project.orbit->azimuth_deg);
  EXPECT_EQ(a.project.orbit->up, b.project.orbit->up);
  EXPECT_EQ(a.project.pan, b.project.pan);
  EXPECT_EQ(a.project.zoom, b.project.zoom);
  EXPECT_EQ(a.project.polylines, b.project.polylines);
  EXPECT_TRUE(a.project.strokes == b.project.strokes);
  EXPECT_EQ(a.regions, b.regions);
  EXPECT_EQ(cv::countNonZero(a.layers.rough != b.layers.rough), 0);
  EXPECT_EQ(cv::countNonZero(a.layers.simplified != b.layers.simplified), 0);
  EXPECT_EQ(cv::countNonZero(a.layers.shaded != b.layers.shaded), 0);
  ASSERT_TRUE(a.vectorization && b.vectorization);
  EXPECT_EQ(a.vectorization->split(80.0f), b.vectorization->split(80.0f));
}

}  // namespace

TEST(ViewSession, ExtractEqualsExtractOfTheFile) {
  const ViewSession session(kBunny, load(kBunny), "");
  ExtractRequest r = request(kBunny, SimplifierMode::None, 320);
  r.view.guess_up = true;
  const std::optional<Extraction> warm = session.extract(r);
  const std::optional<Extraction> cold = extract(r);
  ASSERT_TRUE(warm && cold);
  EXPECT_FALSE(warm->project.strokes.strokes.empty());
  EXPECT_EQ(warm->project.mesh_sha256, sha256_file(kBunny));
  EXPECT_EQ(warm->layers.mesh, session.mesh());  // the session's mesh, not a re-read
  expect_same(*warm, *cold);
}

TEST(ViewSession, NeuralExtractEqualsExtractWithTheWarmNet) {
  const ViewSession session(kBunny, load(kBunny), kModel,
                            {.preview_px = 128, .extract_px = 256, .cancelled = {}});
  ASSERT_TRUE(session.has_model());
  const ExtractRequest r = request(kBunny, SimplifierMode::Neural, 256);
  const std::optional<Extraction> cold = extract(r);
  for (int run = 0; run < 2; ++run) {  // the net reused
    const std::optional<Extraction> warm = session.extract(r);
    ASSERT_TRUE(warm && cold);
    EXPECT_EQ(warm->project.simplifier_model, kModel.string());
    expect_same(*warm, *cold);
  }
}

TEST(ViewSession, VisibleLinesAreTheVisiblePiecesOfTheLineDrawing) {
  const std::shared_ptr<const Mesh> mesh = load(kBunny);
  const ViewSession session(kBunny, mesh, "");
  const Camera camera = view_camera(*mesh, OrbitView{}, Eigen::Vector2d::Zero(), 1.0, 300, 300);
  const LineSet all = extract_visible_lines(*mesh, compute_curvature(*mesh), camera, {});
  std::vector<Polyline> visible;
  for (const Polyline& l : all.polylines)
    if (l.visible) visible.push_back(l);
  for (int run = 0; run < 2; ++run) {  // the second with the scratch of the first
    const LineSet lines = session.visible_lines(camera, {});
    ASSERT_EQ(lines.polylines.size(), visible.size());
    bool contour = false;
    for (std::size_t i = 0; i < visible.size(); ++i) {
      EXPECT_TRUE(lines.polylines[i].visible);
      EXPECT_EQ(lines.polylines[i].type, visible[i].type);
      EXPECT_EQ(lines.polylines[i].image, visible[i].image);
      contour |= lines.polylines[i].type == LineType::Contour;
    }
    EXPECT_TRUE(contour);
  }
}

TEST(ViewSession, PaintingIsThePaintStagesOnTheScaledCamera) {
  const std::shared_ptr<const Mesh> mesh = load(kBunny);
  const ViewSession session(kBunny, mesh, "");
  const ExtractRequest r = request(kBunny, SimplifierMode::None, 1024);
  const std::optional<Project> p = session.painting(r, 400);
  ASSERT_TRUE(p);
  const Camera full = resolve_view(*mesh, r.view).camera;
  EXPECT_EQ(p->camera.width, 400);
  EXPECT_EQ(p->camera.height, 400);
  EXPECT_NEAR(p->camera.focal_px, full.focal_px * 400.0 / 1024.0, 1e-9);
  // The stages by hand at 400 px, the pixel lengths scaled by 400 / 1024.
  PaintOptions o = r.options;
  o.paper = r.painting.paper;
  o.vectorize.min_length_px = 10.0f * 400.0f / 1024.0f;
  o.outline_join.max_gap_px = o.inner_join.max_gap_px = 20.0f * 400.0f / 1024.0f;
  o.outline_join.tangent_px = o.inner_join.tangent_px = 8.0f * 400.0f / 1024.0f;
  const PaintResult by_hand = paint(*mesh, compute_curvature(*mesh), p->camera, o, nullptr);
  EXPECT_GT(p->strokes.num_picked(), 0u);
  EXPECT_EQ(p->polylines, by_hand.polylines);
  EXPECT_TRUE(p->strokes == by_hand.strokes);
  EXPECT_EQ(p->painting.seed, 3u);
}

TEST(ViewSession, PaintingStopsWhenCancelled) {
  const ViewSession session(kBunny, load(kBunny), "");
  StageHooks hooks;
  hooks.cancelled = [] { return true; };
  EXPECT_FALSE(session.painting(request(kBunny, SimplifierMode::None, 512), 256, hooks));
  EXPECT_FALSE(session.extract(request(kBunny, SimplifierMode::None, 256), hooks));
}

TEST(ViewSession, PaintingsAtOnceEqualOneAfterTheOther) {
  const ViewSession session(kBunny, load(kBunny), kModel,
                            {.preview_px = 0, .extract_px = 0, .cancelled = {}});
  const ExtractRequest r = request(kBunny, SimplifierMode::Neural, 512);
  const ExtractRequest small = request(kBunny, SimplifierMode::Neural, 192);
  const std::optional<Project> alone = session.painting(r, 192);
  const std::optional<Extraction> alone_e = session.extract(small);
  std::optional<Project> a, b;
  std::optional<Extraction> e;
  std::thread ta([&] { a = session.painting(r, 192); });
  std::thread tb([&] { b = session.painting(r, 192); });
  std::thread te([&] { e = session.extract(small); });
  ta.join();
  tb.join();
  te.join();
  ASSERT_TRUE(alone && alone_e && a && b && e);
  EXPECT_FALSE(alone->strokes.strokes.empty());
  EXPECT_TRUE(a->strokes == alone->strokes);
  EXPECT_TRUE(b->strokes == alone->strokes);
  EXPECT_EQ(e->project.polylines, alone_e->project.polylines);
  EXPECT_TRUE(e->project.strokes == alone_e->project.strokes);
}

TEST(ViewSession, AChangedFileIsReadAgain) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "suiboku_view_session";
  std::filesystem::create_directories(dir);
  const std::filesystem::path mesh = dir / "mesh.ply";
  std::filesystem::copy_file(kBunny, mesh, std::filesystem::copy_options::overwrite_existing);
  const ViewSession session(mesh, load(mesh), "");
  std::filesystem::copy_file(kModels / "teapot.ply", mesh,
                             std::filesystem::copy_options::overwrite_existing);
  const ExtractRequest r = request(mesh, SimplifierMode::None, 256);
  const std::optional<Extraction> warm = session.extract(r);
  const std::optional<Extraction> cold = extract(r);
  ASSERT_TRUE(warm && cold);
  EXPECT_EQ(warm->project.mesh_sha256, sha256_file(kModels / "teapot.ply"));
  EXPECT_NE(warm->layers.mesh, session.mesh());
  expect_same(*warm, *cold);
  std::filesystem::remove_all(dir);
}

TEST(ViewSession, BuildingStopsWhenCancelled) {
  int polls = 0;
  ViewSessionOptions o;
  o.cancelled = [&] { return ++polls == 2; };  // after the curvature, before the nets
  EXPECT_THROW(ViewSession(kBunny, load(kBunny), kModel, o), Cancelled);
  EXPECT_EQ(polls, 2);
}

TEST(ViewSession, RefusesAnotherMeshAndAMissingModel) {
  const ViewSession session(kBunny, load(kBunny), "");
  EXPECT_FALSE(session.has_model());
  EXPECT_THROW(session.extract(request(kModels / "teapot.ply", SimplifierMode::None, 64)), Error);
  EXPECT_THROW(session.painting(request(kBunny, SimplifierMode::Neural, 256), 128), Error);
  EXPECT_THROW(ViewSession(kBunny, load(kBunny), "/nonexistent/simplifier.onnx"), Error);
}
