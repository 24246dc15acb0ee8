#include "core/lines/visibility.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include <opencv2/core/utility.hpp>

#include "core/mesh/curvature.hpp"
#include "core/mesh/mesh_io.hpp"

#include "tests/support/shapes.hpp"

using namespace suiboku;

namespace {
Camera front_camera(const Mesh& m, Projection p) {
  OrbitView view;  // from +z
  view.projection = p;
  return orbit_camera(view, m.center, m.radius, m.V, 256, 256);
}
}  // namespace

TEST(Visibility, PointsOnTheNearSideAreVisibleAndBehindAreHidden) {
  const Mesh m = test::make_icosphere(3, 1.0f);
  for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
    const Camera cam = front_camera(m, p);
    const DepthBuffer depth = rasterize_depth(m, cam);
    EXPECT_TRUE(point_visible({0.0f, 0.0f, 1.0f}, cam, depth));    // front pole
    EXPECT_FALSE(point_visible({0.0f, 0.0f, -1.0f}, cam, depth));  // back pole
    EXPECT_FALSE(point_visible({0.0f, 0.0f, 0.0f}, cam, depth));   // centre
    EXPECT_FALSE(point_visible({50.0f, 0.0f, 0.0f}, cam, depth));  // outside the image
  }
}

TEST(Visibility, ALineThroughTheSphereIsCutWhereItEnters) {
  const Mesh m = test::make_icosphere(4, 1.0f);
  Camera cam = front_camera(m, Projection::Orthographic);
  cam.focal_px = 50.0;  // 50 px per unit: the whole segment is in the image
  const DepthBuffer depth = rasterize_depth(m, cam);
  // A segment in front of the sphere's centre plane at z = 0 running left to right: it is
  // visible outside the disc |x| > 1 and hidden inside.
  LineSet in;
  Polyline p;
  p.type = LineType::Contour;
  p.points = {{-1.8f, 0.0f, 0.0f}, {1.8f, 0.0f, 0.0f}};
  p.strength = {1.0f, 1.0f};
  in.polylines.push_back(p);
  project_lines(in, cam);
  const LineSet out = remove_hidden_lines(in, cam, depth);
  ASSERT_EQ(out.polylines.size(), 3u);
  EXPECT_TRUE(out.polylines[0].visible);
  EXPECT_FALSE(out.polylines[1].visible);
  EXPECT_TRUE(out.polylines[2].visible);
  const float px_per_unit = static_cast<float>(cam.focal_px);
  EXPECT_NEAR(out.polylines[0].points.back().x(), -1.0f, 1.5f / px_per_unit);
  EXPECT_NEAR(out.polylines[2].points.front().x(), 1.0f, 1.5f / px_per_unit);

  VisibilityOptions drop;
  drop.keep_hidden = false;
  EXPECT_EQ(remove_hidden_lines(in, cam, depth, drop).polylines.size(), 2u);
}

TEST(Visibility, DepthBufferCoversTheDiscAndRecordsDepth) {
  const Mesh m = test::make_icosphere(4, 1.0f);
  const Camera cam = front_camera(m, Projection::Orthographic);
  const DepthBuffer depth = rasterize_depth(m, cam);
  const Eigen::Vector2d c = cam.project(Eigen::Vector3d::Zero());
  const int i = depth.index(static_cast<int>(c.x()), static_cast<int>(c.y()));
  ASSERT_GE(depth.face[static_cast<std::size_t>(i)], 0);
  // Camera z of the front pole: the eye sits 4 radii out (orbit default).
  EXPECT_NEAR(depth.depth_at(i), 3.0f, 0.01f);
  EXPECT_EQ(depth.face[0], -1);  // corner: background
}

TEST(Visibility, BackFaceCullingOnClosedMeshesChangesNothing) {
  Mesh m = test::make_torus(1.0f, 0.4f, 64, 32);  // closed, with self-occlusion from this view
  ASSERT_TRUE(m.closed_outward);
  OrbitView view;
  view.elevation_deg = 30.0;
  const Camera cam = orbit_camera(view, m.center, m.radius, m.V, 300, 300);
  const DepthBuffer culled = rasterize_depth(m, cam);
  m.closed_outward = false;  // forces every face to be rasterized
  const DepthBuffer all = rasterize_depth(m, cam);
  int covered = 0, differ = 0;
  for (std::size_t i = 0; i < all.face.size(); ++i) {
    if (all.face[i] < 0) continue;
    ++covered;
    if (std::abs(culled.depth_at(static_cast<int>(i)) - all.depth_at(static_cast<int>(i))) > 1e-4f)
      ++differ;
  }
  // A ray into a closed polyhedron enters through a front face, so only pixel centres that graze
  // a silhouette edge exactly (fill-rule ties) may differ.
  EXPECT_GT(covered, 10000);
  EXPECT_LE(differ, covered / 1000);
}

// Polylines are cut in chunks over the cores when there are many (the bunny's lines three times
// over): one thread and several give the very same visible and hidden pieces.
TEST(Visibility, ManyLinesPiecesAreTheSameOnOneThreadAndOnMany) {
  const Mesh m = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
  OrbitView view;
  view.azimuth_deg = 30.0;
  view.elevation_deg = 10.0;
  const Camera cam = orbit_camera(view, m.center, m.radius, m.V, 1024, 1024);
  const LineSet once = extract_lines(m, compute_curvature(m), cam, {});
  LineSet lines;
  for (int k = 0; k < 3; ++k)
    lines.polylines.insert(lines.polylines.end(), once.polylines.begin(), once.polylines.end());
  ASSERT_GT(lines.polylines.size(), 2000u);
  const int saved = cv::getNumThreads();
  cv::setNumThreads(1);
  const DepthBuffer depth = rasterize_depth(m, cam);
  const LineSet serial = remove_hidden_lines(lines, cam, depth);
  cv::setNumThreads(3);
  const LineSet parallel = remove_hidden_lines(lines, cam, depth);
  cv::setNumThreads(saved);
  ASSERT_GT(serial.polylines.size(), lines.polylines.size() / 2);
  ASSERT_EQ(parallel.polylines.size(), serial.polylines.size());
  int hidden = 0;
  for (std::size_t i = 0; i < serial.polylines.size(); ++i) {
    const Polyline &a = serial.polylines[i], &b = parallel.polylines[i];
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.visible, b.visible);
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.image, b.image);
    EXPECT_EQ(a.strength, b.strength);
    hidden += a.visible ? 0 : 1;
  }
  EXPECT_GT(hidden, 0);  // the comparison covers cut lines, not only whole ones
}
