#include "core/lines/lines.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core/utility.hpp>

#include "core/lines/line_filters.hpp"
#include "core/lines/visibility.hpp"
#include "core/mesh/mesh_io.hpp"
#include "core/mesh/subdivision.hpp"
#include "core/view/depth_buffer.hpp"
#include "tests/support/line_sets.hpp"
#include "tests/support/shapes.hpp"

using namespace suiboku;

using test::only_lines;
using test::square_camera;

namespace {

// The same lines, polyline by polyline: type, visibility, loop, points, image points, strength.
void expect_same_lines(const LineSet& a, const LineSet& b) {
  ASSERT_EQ(a.polylines.size(), b.polylines.size());
  for (std::size_t i = 0; i < a.polylines.size(); ++i) {
    EXPECT_EQ(a.polylines[i].type, b.polylines[i].type) << i;
    EXPECT_EQ(a.polylines[i].visible, b.polylines[i].visible) << i;
    EXPECT_EQ(a.polylines[i].closed, b.polylines[i].closed) << i;
    EXPECT_EQ(a.polylines[i].points, b.polylines[i].points) << i;
    EXPECT_EQ(a.polylines[i].image, b.polylines[i].image) << i;
    EXPECT_EQ(a.polylines[i].strength, b.polylines[i].strength) << i;
  }
}

}  // namespace

TEST(Lines, SphereContourIsACircleOfTheExpectedRadiusOrthographic) {
  const float R = 1.0f;
  const Mesh m = test::make_icosphere(5, R);
  const Curvature c = compute_curvature(m);
  Camera cam = square_camera(m,
                             {.azimuth_deg = 23.0,
                              .elevation_deg = 17.0,
                              .projection = Projection::Orthographic,
                              .fit_margin = -1.0},
                             1024);
  cam.focal_px = 450.0;  // pixels per unit: the circle's radius is 450 px
  const LineSet lines = extract_visible_lines(m, c, cam, only_lines(LineType::Contour));
  ASSERT_EQ(lines.polylines.size(), 1u);  // one chain, all visible
  const Polyline& oc = lines.polylines[0];
  EXPECT_TRUE(oc.closed);
  EXPECT_TRUE(oc.visible);
  EXPECT_GT(oc.points.size(), 200u);
  const Eigen::Vector2f centre = cam.project(Eigen::Vector3d::Zero()).cast<float>();
  float worst = 0.0f;
  for (const auto& q : oc.image) worst = std::max(worst, std::abs((q - centre).norm() - 450.0f));
  EXPECT_LT(worst, 0.5f);
  EXPECT_NEAR(image_length(oc), 2.0f * std::numbers::pi_v<float> * 450.0f, 2.0f);
}

TEST(Lines, SphereHasNoSuggestiveContoursOrCreases) {
  const Mesh m = test::make_icosphere(4, 1.0f);
  const Curvature c = compute_curvature(m);
  const Camera cam = square_camera(m, {.azimuth_deg = 40.0}, 512);
  LineOptions opt;
  opt.types = LineTypeSet{}.add(LineType::Suggestive).add(LineType::Crease).add(LineType::Boundary);
  EXPECT_TRUE(extract_lines(m, c, cam, opt).polylines.empty());
}

TEST(Lines, CubeBackEdgesAreHiddenAndFrontCreasesDrawn) {
  const Mesh m =
      test::make_cube(1.0f, 4);  // subdivided faces: interior edges are flat, not creases
  const Curvature c = compute_curvature(m);
  const Camera cam = square_camera(m, {.azimuth_deg = 35.0, .elevation_deg = 25.0}, 1024);
  const LineSet lines = extract_visible_lines(m, c, cam, only_lines(LineType::Crease));

  // Expected by another route: on a convex solid an edge is seen iff one of its two faces faces
  // the eye. Classify each of the 12 cube edges by its two face normals.
  const Eigen::Vector3d eye = cam.eye();
  const auto faces_eye = [&](const Eigen::Vector3d& n) {
    return n.dot(eye - n) > 0.0;
  };  // face plane n·x = 1
  float front_len = 0.0f, back_len = 0.0f;
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      for (int sa = -1; sa <= 1; sa += 2)
        for (int sb = -1; sb <= 1; sb += 2) {
          Eigen::Vector3d na = Eigen::Vector3d::Zero(), nb = Eigen::Vector3d::Zero();
          na[a] = sa;
          nb[b] = sb;
          const int axis = 3 - a - b;
          Eigen::Vector3d p0 = na + nb, p1 = na + nb;
          p0[axis] = -1;
          p1[axis] = 1;
          const float len = static_cast<float>((cam.project(p1) - cam.project(p0)).norm());
          (faces_eye(na) || faces_eye(nb) ? front_len : back_len) += len;
        }
  float visible = 0.0f, hidden = 0.0f;
  for (const Polyline& p : lines.polylines) (p.visible ? visible : hidden) += image_length(p);
  EXPECT_GT(back_len, 100.0f);  // the view does show three back edges
  EXPECT_NEAR(visible, front_len, 4.0f);
  EXPECT_NEAR(hidden, back_len, 4.0f);
  // And every visible point lies on a front edge: hidden-ness and position agree. (Within 3 px
  // of a silhouette corner a back edge may show: points are tested one pixel around.)
  const auto near_corner = [&](const Eigen::Vector3f& x) {
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
      if ((cam.project(corner) - cam.project(x.cast<double>())).norm() < 3.0) return true;
    }
    return false;
  };
  for (const Polyline& p : lines.polylines) {
    if (!p.visible) continue;
    for (const auto& x : p.points) {
      if (near_corner(x)) continue;
      int on_faces = 0;
      bool seen = false;
      for (int k = 0; k < 3; ++k)
        if (std::abs(std::abs(x[k]) - 1.0f) < 1e-4f) {
          ++on_faces;
          Eigen::Vector3d n = Eigen::Vector3d::Zero();
          n[k] = x[k] > 0 ? 1 : -1;
          seen = seen || faces_eye(n);
        }
      EXPECT_GE(on_faces, 2);
      EXPECT_TRUE(seen);
    }
  }
}

TEST(Lines, ACubeWithEveryLineTypeDrawsOnlyItsCreases) {
  // Averaged corner normals would put false contours across the faces; the faces touching the
  // creases carry no smooth-surface lines.
  for (int n : {1, 4}) {
    const Mesh m = test::make_cube(1.0f, n);
    const Camera cam = square_camera(m, {.azimuth_deg = 35.0, .elevation_deg = 25.0}, 512);
    const LineSet lines = extract_lines(m, compute_curvature(m), cam);
    ASSERT_FALSE(lines.polylines.empty());
    for (const Polyline& p : lines.polylines) EXPECT_EQ(p.type, LineType::Crease) << n;
  }
}

TEST(Lines, SharpEdgesWhoseNormalsFitTheirFacesKeepTheirContours) {
  // A 12-sided cylinder: neighbouring faces turn by 30°, so at a 25° crease angle every
  // lengthwise edge is a crease, yet each vertex normal is only 15° off its faces. The surface
  // is still smooth enough for contours, and they are drawn (two silhouette lines down its sides).
  const Mesh m = test::make_cylinder(0.5f, 2.0f, 12, 8);
  LineOptions oc = only_lines(LineType::Contour);
  oc.crease_angle_deg = 25.0f;
  ASSERT_EQ(crease_edges(m, oc.crease_angle_deg).size(), 12u * 8u);
  const Camera cam = square_camera(m, {.azimuth_deg = 7.0}, 512);
  float length = 0.0f;
  for (const Polyline& p : extract_lines(m, compute_curvature(m), cam, oc).polylines)
    length += image_length(p);
  const float height_px = static_cast<float>(
      (cam.project(Eigen::Vector3d(0, 1, 0)) - cam.project(Eigen::Vector3d(0, -1, 0))).norm());
  EXPECT_GT(length, 1.5f * height_px);
}

TEST(Lines, TorusHasSuggestiveContoursOnItsInnerSide) {
  const float R = 1.0f, r = 0.4f;
  const Mesh m = test::make_torus(R, r, 256, 128);
  const Curvature c = compute_curvature(m);
  const Camera cam =
      square_camera(m, {.azimuth_deg = 10.0, .elevation_deg = 35.0}, 1024);  // oblique
  const LineSet lines = extract_visible_lines(m, c, cam, only_lines(LineType::Suggestive));
  float inner = 0.0f, outer = 0.0f;
  for (const Polyline& p : lines.polylines) {
    if (!p.visible) continue;
    for (std::size_t i = 0; i + 1 < p.points.size(); ++i) {
      const float rho = std::hypot(p.points[i].x(), p.points[i].z());
      const float len = (p.image[i + 1] - p.image[i]).norm();
      (rho < R ? inner : outer) += len;
    }
  }
  EXPECT_GT(inner, 60.0f);          // visible SCs extending the inner contour's ends, in pixels
  EXPECT_LT(outer, 0.05f * inner);  // all of it where the torus is saddle-shaped
  // Faded strengths lie in [0, 1].
  for (const Polyline& p : lines.polylines)
    for (float s : p.strength) EXPECT_TRUE(s >= 0.0f && s <= 1.0f);
}

TEST(Lines, RaisingTheSuggestiveContourThresholdOnlyRemovesLines) {
  const Mesh m = test::make_torus(1.0f, 0.4f, 192, 96);
  const Curvature c = compute_curvature(m);
  const Camera cam = square_camera(m, {.elevation_deg = 35.0}, 1024);
  // tanθ·D_wκr − threshold only falls as the threshold rises, so the kept set shrinks.
  float previous = 1e30f;
  for (float threshold : {0.0f, 0.01f, 0.05f, 0.2f}) {
    LineOptions opt = only_lines(LineType::Suggestive);
    opt.sc_threshold = threshold;
    float length = 0.0f;
    for (const Polyline& p : extract_lines(m, c, cam, opt).polylines) length += image_length(p);
    EXPECT_LT(length, previous) << threshold;
    previous = length;
  }
}

TEST(Lines, ApparentRidgesReproduceTheCylinderOutline) {
  // A cylinder seen from the side: the AR definition reproduces the silhouette (q1 → ∞ at
  // n·v → 0), so apparent ridges appear along both vertical outlines.
  const Mesh m = test::make_cylinder(0.5f, 2.0f, 128, 32);
  const Curvature c = compute_curvature(m);
  const Camera cam = square_camera(m, {.fit_margin = 0.1}, 512);
  const LineSet lines = extract_lines(m, c, cam, only_lines(LineType::ApparentRidge));
  ASSERT_FALSE(lines.polylines.empty());
  const float cx = static_cast<float>(cam.project(Eigen::Vector3d::Zero()).x());
  float left = 0.0f, right = 0.0f;
  for (const Polyline& p : lines.polylines)
    for (std::size_t i = 0; i + 1 < p.image.size(); ++i)
      (p.image[i].x() < cx ? left : right) += (p.image[i + 1] - p.image[i]).norm();
  EXPECT_GT(left, 100.0f);
  EXPECT_GT(right, 100.0f);
}

TEST(Lines, BunnyLinesAreStableFromRunToRun) {
  const Mesh m = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
  const Curvature c1 = compute_curvature(m), c2 = compute_curvature(m);
  const Camera cam = square_camera(m, {.azimuth_deg = 30.0, .elevation_deg = 10.0}, 1024);
  const LineSet a = extract_visible_lines(m, c1, cam, {}),
                b = extract_visible_lines(m, c2, cam, {});
  expect_same_lines(a, b);
  // Every line type the bunny has shows up, and most contour chains are long.
  int count[kLineTypeCount] = {};
  for (const Polyline& p : a.polylines)
    if (p.visible) ++count[static_cast<int>(p.type)];
  EXPECT_GT(count[static_cast<int>(LineType::Contour)], 0);
  EXPECT_GT(count[static_cast<int>(LineType::Suggestive)], 0);
  EXPECT_GT(count[static_cast<int>(LineType::ApparentRidge)], 0);
}

// An inside-out copy of the bunny (every face wound the other way, as some exporters write
// them) draws the bunny's lines: build_mesh turns it outward. Without that, kr changes sign, the
// contours' kr > 0 trimming drops almost all of them and the suggestive contours move to the
// concave side.
TEST(Lines, AnInsideOutBunnyDrawsTheBunnysLines) {
  const Mesh bunny = load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply");
  RowMatrixX3i inside_out = bunny.F;
  inside_out.col(1).swap(inside_out.col(2));
  const Mesh turned = build_mesh(bunny.V, inside_out, "inside-out bunny");
  const Camera cam = square_camera(bunny, {.azimuth_deg = 30.0, .elevation_deg = 10.0}, 1024);
  const LineSet want = extract_visible_lines(bunny, compute_curvature(bunny), cam, {}),
                got = extract_visible_lines(turned, compute_curvature(turned), cam, {});
  for (int t = 0; t < kLineTypeCount; ++t) {
    float want_length = 0.0f, got_length = 0.0f;
    for (const Polyline& p : want.polylines)
      if (p.visible && static_cast<int>(p.type) == t) want_length += image_length(p);
    for (const Polyline& p : got.polylines)
      if (p.visible && static_cast<int>(p.type) == t) got_length += image_length(p);
    EXPECT_NEAR(got_length, want_length, 0.01f * want_length + 1.0f) << "line type " << t;
  }
}

// The per-vertex and per-face passes run over the cores on big meshes (the subdivided bunny,
// 301,632 faces, is one): one thread and several give the very same polylines, with a fresh
// workspace and with a warm one.
TEST(Lines, BigMeshLinesAreTheSameOnOneThreadAndOnMany) {
  const Mesh m = subdivide_loop(load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply"));
  ASSERT_GT(m.num_faces(), 300000);
  const Curvature c = compute_curvature(m);
  const Camera cam = square_camera(m, {.azimuth_deg = 30.0, .elevation_deg = 10.0}, 1024);
  const int saved = cv::getNumThreads();
  cv::setNumThreads(1);
  const LineSet serial = extract_lines(m, c, cam, {});
  LineWorkspace ws;
  std::vector<LineSet> parallel;
  for (int threads : {4, 3, 2}) {
    cv::setNumThreads(threads);
    parallel.push_back(extract_lines(m, c, cam, {}, ws));
  }
  cv::setNumThreads(saved);
  ASSERT_GT(serial.polylines.size(), 100u);
  for (const LineSet& p : parallel) {
    expect_same_lines(p, serial);
  }
}
