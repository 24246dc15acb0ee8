#include "core/shading.hpp"

#include <gtest/gtest.h>

#include "tests/support/shapes.hpp"

using namespace suiboku;

TEST(Shading, SphereIsBrightestTowardsTheLightAndTheGroundIsWhite) {
  const Mesh m = test::make_icosphere(4, 1.0f);
  OrbitView view;
  const Camera cam = orbit_camera(view, m.center, m.radius, m.V, 200, 200);
  ShadingOptions opt;
  opt.light_dir = {0.0f, 0.0f, -1.0f};  // head-on light
  const cv::Mat img = render_shaded(m, cam, rasterize_depth(m, cam), opt);
  EXPECT_EQ(img.at<unsigned char>(0, 0), 255);
  EXPECT_GT(img.at<unsigned char>(100, 100), 245);  // facing the light
  // Near the rim the surface turns away: darker, but still lit by the ambient term.
  const Eigen::Vector2d c = cam.project(Eigen::Vector3d::Zero());
  const Eigen::Vector2d rim = cam.project(Eigen::Vector3d(0.97, 0.0, 0.0));
  (void)c;
  const unsigned char edge = img.at<unsigned char>(static_cast<int>(rim.y()), static_cast<int>(rim.x()));
  EXPECT_LT(edge, 180);
  EXPECT_GE(edge, static_cast<unsigned char>(255 * opt.ambient) - 1);
}
