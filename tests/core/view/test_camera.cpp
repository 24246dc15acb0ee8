#include "core/view/camera.hpp"

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/view/camera_io.hpp"
#include "tests/support/shapes.hpp"
#include "tests/support/temp_dir.hpp"

using namespace suiboku;

TEST(Camera, OrbitLooksAtTheCentreFromTheGivenDirection) {
  const Mesh m = test::make_icosphere(2, 1.0f);
  OrbitView view;
  view.azimuth_deg = 90.0;  // from +x
  view.elevation_deg = 0.0;
  view.distance_radii = 5.0;
  view.fit_margin = -1.0;
  const Camera cam = orbit_camera(view, m.center, m.radius, m.V, 800, 600);
  EXPECT_TRUE(cam.eye().isApprox(Eigen::Vector3d(5.0 * m.radius, 0, 0), 1e-9));
  EXPECT_TRUE(cam.forward().isApprox(Eigen::Vector3d(-1, 0, 0), 1e-9));
  const Eigen::Vector2d c = cam.project(Eigen::Vector3d::Zero());
  EXPECT_NEAR(c.x(), 400.0, 1e-9);
  EXPECT_NEAR(c.y(), 300.0, 1e-9);
  // +y is up: a point above the centre projects above the image centre (smaller v).
  EXPECT_LT(cam.project(Eigen::Vector3d(0, 0.5, 0)).y(), 300.0);
}

TEST(Camera, FrameToFitLeavesTheMargin) {
  const Mesh m = test::make_cube(1.0f);
  OrbitView view;
  view.azimuth_deg = 30.0;
  view.elevation_deg = 20.0;
  view.fit_margin = 0.1;
  for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
    view.projection = p;
    const Camera cam = orbit_camera(view, m.center, m.radius, m.V, 1000, 500);
    double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
    for (int v = 0; v < m.num_vertices(); ++v) {
      const Eigen::Vector2d q = cam.project(m.V.row(v).transpose().cast<double>());
      lo_x = std::min(lo_x, q.x()), hi_x = std::max(hi_x, q.x());
      lo_y = std::min(lo_y, q.y()), hi_y = std::max(hi_y, q.y());
    }
    // The limiting axis (height) touches the margin; the box is centred.
    EXPECT_NEAR(lo_y, 50.0, 1e-6);
    EXPECT_NEAR(hi_y, 450.0, 1e-6);
    EXPECT_NEAR(0.5 * (lo_x + hi_x), 500.0, 1e-6);
    EXPECT_GT(lo_x, 100.0);
  }
}

TEST(CameraFile, RoundTripsExactly) {
  test::TempDir dir;
  const Mesh m = test::make_icosphere(1, 1.0f);
  OrbitView view;
  view.azimuth_deg = 12.5;
  view.elevation_deg = -7.0;
  view.projection = Projection::Orthographic;
  const Camera cam = orbit_camera(view, m.center, m.radius, m.V, 640, 480);
  save_camera_file(dir.file("cam.json"), cam, view);
  const CameraFile back = load_camera_file(dir.file("cam.json"));
  ASSERT_TRUE(back.camera && back.orbit);
  EXPECT_EQ(back.camera->world_to_camera, cam.world_to_camera);
  EXPECT_EQ(back.camera->focal_px, cam.focal_px);
  EXPECT_EQ(back.camera->principal_px, cam.principal_px);
  EXPECT_EQ(back.camera->width, 640);
  EXPECT_EQ(back.camera->projection, Projection::Orthographic);
  EXPECT_EQ(back.orbit->azimuth_deg, 12.5);
}

namespace {
void expect_field_error(const std::string& json, const std::string& field) {
  try {
    parse_camera_json(json, "cam.json");
    FAIL() << "accepted: " << json;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cam.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find(field), std::string::npos) << msg;
  }
}
const char* kGood =
    R"("width": 100, "height": 100, "focal_px": 50, "world_to_camera": [[1,0,0,0],[0,1,0,0],[0,0,1,5],[0,0,0,1]])";
}  // namespace

TEST(CameraFile, MalformedFilesNameTheField) {
  expect_field_error("{", "not valid JSON");
  expect_field_error("[1,2]", "must be a JSON object");
  expect_field_error(std::string("{") + kGood + "}", "suiboku_camera");
  expect_field_error(std::string(R"({"suiboku_camera": 99, )") + kGood + "}", "suiboku_camera");
  expect_field_error(R"({"suiboku_camera": 1})", "neither");
  expect_field_error(
      R"({"suiboku_camera": 1, "width": 100, "height": 100, "world_to_camera": [[1,0,0,0],[0,1,0,0],[0,0,1,5],[0,0,0,1]]})",
      "focal_px");
  expect_field_error(
      R"({"suiboku_camera": 1, "width": "wide", "height": 100, "focal_px": 5, "world_to_camera": []})",
      "width");
  expect_field_error(
      R"({"suiboku_camera": 1, "width": 100, "height": 100, "focal_px": 50, "world_to_camera": [[2,0,0,0],[0,1,0,0],[0,0,1,5],[0,0,0,1]]})",
      "world_to_camera");
  expect_field_error(
      R"({"suiboku_camera": 1, "width": 100, "height": 100, "focal_px": 50, "world_to_camera": [[1,0,0],[0,1,0,0],[0,0,1,5],[0,0,0,1]]})",
      "world_to_camera[0]");
  expect_field_error(
      R"({"suiboku_camera": 1, "projection": "fisheye", )" + std::string(kGood) + "}",
      "projection");
  expect_field_error(R"({"suiboku_camera": 1, "orbit": {"azimuth_deg": 1}})",
                     "orbit.elevation_deg");
  expect_field_error(
      R"({"suiboku_camera": 1, "orbit": {"azimuth_deg": 1, "elevation_deg": 2, "distance_radii": 0.5}})",
      "orbit.distance_radii");
}

TEST(CameraFile, MissingFileIsAnError) {
  EXPECT_THROW(load_camera_file("/nonexistent/cam.json"), Error);
}
