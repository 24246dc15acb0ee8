#include "core/pipeline/line_drawing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/support/line_sets.hpp"
#include "tests/support/shapes.hpp"

using namespace suiboku;

// A sphere's line drawing, checked against its geometry: curvature 1 / r everywhere, and every
// visible occluding contour on the circle the silhouette cone projects to, all of it drawn.
TEST(LineDrawing, ASphereIsItsSilhouetteCircleAndCurvatureOneOverR) {
  const float r = 2.0f;
  const Mesh sphere = test::make_icosphere(4, r);
  const Camera camera =
      test::square_camera(sphere, {.azimuth_deg = 30.0, .elevation_deg = 20.0}, 400);
  const LineDrawing drawing = line_drawing(sphere, camera, test::only_lines(LineType::Contour));

  EXPECT_NEAR(drawing.curvature.k1.cwiseAbs().mean(), 1.0f / r, 0.05f / r);
  EXPECT_NEAR(drawing.curvature.k2.cwiseAbs().mean(), 1.0f / r, 0.05f / r);
  EXPECT_GT(drawing.curvature.feature_size, 0.0f);

  // The silhouette of a sphere seen from distance d: a cone of half angle asin(r / d) about the
  // view axis, so its image is a circle around the centre's projection.
  const Eigen::Vector3d c = camera.to_camera(sphere.center.cast<double>());
  const double half_angle = std::asin(r / c.norm());
  const double radius_px = camera.focal_px * std::tan(half_angle);
  const Eigen::Vector2d centre_px = camera.project(sphere.center.cast<double>());
  std::vector<double> angles;
  for (const Polyline& line : drawing.lines.polylines) {
    EXPECT_EQ(line.type, LineType::Contour);
    EXPECT_TRUE(line.visible);
    for (const Eigen::Vector2f& p : line.image) {
      const Eigen::Vector2d d = p.cast<double>() - centre_px;
      EXPECT_NEAR(d.norm(), radius_px, 0.02 * radius_px);
      angles.push_back(std::atan2(d.y(), d.x()));
    }
  }
  // The whole circle is drawn: no gap of more than 5° between neighbouring points.
  ASSERT_GT(angles.size(), 72u);
  std::sort(angles.begin(), angles.end());
  angles.push_back(angles.front() + 2.0 * M_PI);
  for (std::size_t i = 1; i < angles.size(); ++i)
    EXPECT_LT(angles[i] - angles[i - 1], 5.0 * M_PI / 180.0) << "gap after " << angles[i - 1];
}
