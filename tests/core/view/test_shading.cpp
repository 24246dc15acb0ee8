#include "core/view/shading.hpp"

#include <gtest/gtest.h>

#include <set>

#include "tests/support/shapes.hpp"

using namespace suiboku;

TEST(Shading, SphereIsBrightestTowardsTheLightAndTheGroundIsWhite) {
  const Mesh m = test::make_icosphere(4, 1.0f);
  OrbitView view;
  const Camera cam = orbit_camera(view, m.center, m.radius, m.V, 200, 200);
  ShadingOptions opt;
  opt.light_dir = {0.0f, 0.0f, -1.0f};  // head-on light
  opt.supersample = 1;
  const cv::Mat img = render_shaded(m, cam, opt);
  EXPECT_EQ(img.at<unsigned char>(0, 0), 255);
  EXPECT_GT(img.at<unsigned char>(100, 100), 245);  // facing the light
  // Near the rim the surface turns away: darker, but still lit by the ambient term.
  const Eigen::Vector2d rim = cam.project(Eigen::Vector3d(0.97, 0.0, 0.0));
  const unsigned char edge =
      img.at<unsigned char>(static_cast<int>(rim.y()), static_cast<int>(rim.x()));
  EXPECT_LT(edge, 180);
  EXPECT_GE(edge, static_cast<unsigned char>(255 * opt.ambient) - 1);
}

TEST(Shading, SupersamplingSmoothsTheSilhouette) {
  const Mesh m = test::make_icosphere(4, 1.0f);
  const Camera cam = orbit_camera(OrbitView{}, m.center, m.radius, m.V, 120, 120);
  ShadingOptions one, four;
  one.supersample = 1;
  four.supersample = 4;
  const cv::Mat hard = render_shaded(m, cam, one), soft = render_shaded(m, cam, four);
  ASSERT_EQ(soft.size(), hard.size());
  // Silhouette pixels get intermediate values: more distinct grey levels on the rim, and the
  // two images agree away from it.
  const auto rim_levels = [](const cv::Mat& img) {
    std::set<int> levels;
    for (int x = 0; x < img.cols; ++x) levels.insert(img.at<unsigned char>(60, x));
    return levels.size();
  };
  EXPECT_GT(rim_levels(soft), rim_levels(hard));
  EXPECT_NEAR(soft.at<unsigned char>(60, 60), hard.at<unsigned char>(60, 60), 3);
  EXPECT_EQ(scaled_camera(cam, 4).project(Eigen::Vector3d(0.3, 0.2, 0.1)),
            4.0 * cam.project(Eigen::Vector3d(0.3, 0.2, 0.1)));
}
