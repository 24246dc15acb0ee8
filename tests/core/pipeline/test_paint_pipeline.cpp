#include "core/pipeline/paint_pipeline.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "core/view/silhouette.hpp"
#include "tests/support/shapes.hpp"

using namespace suiboku;

namespace {

struct Torus {
  Mesh mesh = test::make_torus(1.0f, 0.35f, 48, 24);
  Curvature curv = compute_curvature(mesh);
  Camera camera;
  Torus() {
    OrbitView v;
    v.elevation_deg = 35.0;
    camera = orbit_camera(v, mesh.center, mesh.radius, mesh.V, 200, 200);
  }
};

}  // namespace

TEST(PaintPipeline, SimplifierModeNamesRoundTrip) {
  for (const SimplifierMode m : {SimplifierMode::Neural, SimplifierMode::None})
    EXPECT_EQ(parse_simplifier_mode(simplifier_mode_name(m)), m);
  EXPECT_FALSE(parse_simplifier_mode("Neural"));
  EXPECT_FALSE(parse_simplifier_mode(""));
}

TEST(PaintPipeline, WithoutASimplifierTheRoughDrawingIsBinarisedAtHalfInk) {
  cv::Mat rough(4, 4, CV_8UC1);
  for (int i = 0; i < 16; ++i)
    rough.at<std::uint8_t>(i / 4, i % 4) = static_cast<std::uint8_t>(i * 16);
  PaintOptions o;
  o.simplifier = SimplifierMode::None;
  const cv::Mat b = simplified_drawing(rough, o, nullptr);
  for (int i = 0; i < 16; ++i)
    EXPECT_EQ(b.at<std::uint8_t>(i / 4, i % 4), i * 16 >= 128 ? 255 : 0) << i;
  o.simplifier = SimplifierMode::Neural;
  EXPECT_THROW(simplified_drawing(rough, o, nullptr), Error);  // no silent fallback
}

TEST(PaintPipeline, PaintIsItsStagesInOrder) {
  const Torus t;
  PaintOptions o;
  o.simplifier = SimplifierMode::None;
  o.pick = DefaultPick::All;
  const PaintResult r = paint(t.mesh, t.curv, t.camera, o, nullptr);
  const cv::Mat rough = rough_drawing(t.mesh, t.curv, t.camera, o.lines);
  EXPECT_EQ(cv::countNonZero(r.rough != rough), 0);
  EXPECT_EQ(cv::countNonZero(r.mask != silhouette_mask(t.mesh, t.camera)), 0);
  const std::vector<Polyline2D> polylines = vectorize(r.simplified, o.vectorize);
  ASSERT_FALSE(polylines.empty());
  EXPECT_EQ(r.polylines, polylines);
  ASSERT_EQ(r.regions.size(), polylines.size());
  EXPECT_EQ(r.strokes.num_picked(), polylines.size());  // DefaultPick::All
  ASSERT_TRUE(r.vectorization);
  EXPECT_EQ(r.vectorization->split(o.vectorize.mu), polylines);
}

TEST(PaintPipeline, HooksSeeTheStagesAndCanStopBeforeAny) {
  const Torus t;
  PaintOptions o;
  o.simplifier = SimplifierMode::None;
  std::vector<std::string> seen;
  StageHooks hooks;
  hooks.progress = [&](int, const char* s) { seen.emplace_back(s); };
  ASSERT_TRUE(paint(t.mesh, t.curv, t.camera, o, nullptr, hooks));
  EXPECT_EQ(seen, (std::vector<std::string>{"lines", "simplifier", "silhouette", "vectorization"}));
  hooks.cancelled = [] { return true; };
  seen.clear();
  EXPECT_FALSE(paint(t.mesh, t.curv, t.camera, o, nullptr, hooks));
  EXPECT_EQ(seen.size(), 1u);
}
