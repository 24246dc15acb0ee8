#include "core/view/camera_io.hpp"

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

namespace {

Camera sample_camera() {
  Camera c;
  c.width = 640;
  c.height = 480;
  c.focal_px = 812.5;
  c.principal_px = {321.25, 239.5};
  c.projection = Projection::Orthographic;
  c.world_to_camera.topRightCorner<3, 1>() = Eigen::Vector3d(0.5, -1.25, 7.0);
  c.world_to_camera.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(0, 1, 0)).toRotationMatrix();
  return c;
}

}  // namespace

TEST(CameraIo, ACameraAndItsOrbitRoundTripThroughAFile) {
  const test::TempDir dir;
  OrbitView orbit;
  orbit.azimuth_deg = 42.0;
  orbit.fit_margin = -1.0;
  const Camera c = sample_camera();
  const auto file = dir.file("cam.json");
  save_camera_file(file, c, orbit);
  const CameraFile back = load_camera_file(file);
  ASSERT_TRUE(back.camera && back.orbit);
  EXPECT_TRUE(back.camera->world_to_camera.isApprox(c.world_to_camera, 1e-12));
  EXPECT_EQ(back.camera->focal_px, c.focal_px);
  EXPECT_EQ(back.camera->principal_px, c.principal_px);
  EXPECT_EQ(back.camera->width, 640);
  EXPECT_EQ(back.camera->projection, Projection::Orthographic);
  EXPECT_EQ(back.orbit->azimuth_deg, 42.0);
  EXPECT_EQ(back.orbit->fit_margin, -1.0);
  EXPECT_EQ(parse_camera_json(camera_to_json(c, std::nullopt), "x").orbit, std::nullopt);
}

TEST(CameraIo, AnOrbitOnlyFileAndBadFilesNamingTheField) {
  const CameraFile orbit_only = parse_camera_json(
      R"({"suiboku_camera": 1, "orbit": {"azimuth_deg": 10, "elevation_deg": 5,
          "distance_radii": 4, "fov_deg": 30, "fit_margin": 0.05}})",
      "o.json");
  EXPECT_FALSE(orbit_only.camera);
  ASSERT_TRUE(orbit_only.orbit);
  EXPECT_EQ(orbit_only.orbit->elevation_deg, 5.0);
  try {
    parse_camera_json(R"({"suiboku_camera": 1, "orbit": {"azimuth_deg": "ten"}})", "b.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("b.json"), std::string::npos) << what;
    EXPECT_NE(what.find("azimuth_deg"), std::string::npos) << what;
  }
  const test::TempDir dir;
  EXPECT_THROW(load_camera_file(dir.file("missing.json")), Error);
}
