#include "core/pipeline/view_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/base/error.hpp"
#include "tests/support/shapes.hpp"

using namespace suiboku;

namespace {

const Mesh& sphere() {
  static const Mesh m = test::make_icosphere(2, 1.5f);
  return m;
}

OrbitView sample_view() {
  OrbitView v;
  v.azimuth_deg = 25.0;
  v.elevation_deg = -10.0;
  return v;
}

}  // namespace

TEST(ViewCamera, NoPanNoZoomIsTheOrbitCameraExactly) {
  const Mesh& m = sphere();
  const Camera a = view_camera(m, sample_view(), Eigen::Vector2d::Zero(), 1.0, 320, 240);
  const Camera b = orbit_camera(sample_view(), m.center, m.radius, m.V, 320, 240);
  EXPECT_EQ(a.world_to_camera, b.world_to_camera);
  EXPECT_EQ(a.focal_px, b.focal_px);
  EXPECT_EQ(a.principal_px, b.principal_px);
  EXPECT_EQ(a.width, 320);
  EXPECT_EQ(a.height, 240);
}

TEST(ViewCamera, ZoomScalesAndPanShiftsTheImage) {
  const Mesh& m = sphere();
  const Camera framed = view_camera(m, sample_view(), Eigen::Vector2d::Zero(), 1.0, 400, 200);
  const Camera moved = view_camera(m, sample_view(), Eigen::Vector2d(0.25, -0.5), 2.0, 400, 200);
  // A vertex's offset from the principal point doubles; the principal point moves by pan × size.
  const Eigen::Vector3d p = m.V.row(7).cast<double>().transpose();
  const Eigen::Vector2d a = framed.project(p) - framed.principal_px;
  const Eigen::Vector2d b = moved.project(p) - moved.principal_px;
  EXPECT_NEAR((b - 2.0 * a).norm(), 0.0, 1e-9);
  EXPECT_NEAR(moved.principal_px.x() - framed.principal_px.x(), 100.0, 1e-12);
  EXPECT_NEAR(moved.principal_px.y() - framed.principal_px.y(), -100.0, 1e-12);
}

TEST(ViewCamera, ResolvesAFixedCameraAsIsAndRefusesAnEmptyRequest) {
  Camera fixed;
  fixed.width = 64;
  fixed.focal_px = 123.0;
  ViewRequest r;
  r.camera = fixed;
  r.zoom = 3.0;  // ignored with a fixed camera
  const ViewChoice c = resolve_view(sphere(), r);
  EXPECT_EQ(c.camera.focal_px, 123.0);
  EXPECT_EQ(c.camera.width, 64);
  ASSERT_TRUE(c.orbit);  // the request's orbit is recorded
  r.orbit.reset();
  EXPECT_FALSE(resolve_view(sphere(), r).orbit);
  r.camera.reset();
  EXPECT_THROW(resolve_view(sphere(), r), Error);
}

TEST(ViewCamera, ResolvesAnOrbitWithItsSize) {
  ViewRequest r;
  r.orbit = sample_view();
  r.width = 200;
  r.height = 100;
  const ViewChoice c = resolve_view(sphere(), r);
  EXPECT_EQ(c.camera.width, 200);
  EXPECT_EQ(c.camera.height, 100);
  EXPECT_EQ(c.orbit->azimuth_deg, 25.0);
}

TEST(ViewInteraction, DragsOrbitAndPanWheelZooms) {
  OrbitView v;
  orbit_by_drag(v, {20.0, 10.0});  // half a degree a pixel, dragging right turns left
  EXPECT_DOUBLE_EQ(v.azimuth_deg, -10.0);
  EXPECT_DOUBLE_EQ(v.elevation_deg, 5.0);
  orbit_by_drag(v, {0.0, 1000.0});
  EXPECT_DOUBLE_EQ(v.elevation_deg, 89.0);  // never over the pole
  orbit_by_drag(v, {-1000.0, 0.0});
  EXPECT_LT(std::abs(v.azimuth_deg), 360.0);  // wrapped

  const Eigen::Vector2d pan = pan_by_drag({0.1, 0.0}, {50.0, -25.0}, 100);
  EXPECT_DOUBLE_EQ(pan.x(), 0.6);
  EXPECT_DOUBLE_EQ(pan.y(), -0.25);
  EXPECT_DOUBLE_EQ(pan_by_drag({0, 0}, {5.0, 0.0}, 0).x(), 5.0);  // a zero-sized view: no blow-up

  EXPECT_NEAR(zoom_by_wheel(1.0, 120.0), std::pow(1.0015, 120.0), 1e-12);
  EXPECT_LT(zoom_by_wheel(1.0, -120.0), 1.0);
  EXPECT_DOUBLE_EQ(zoom_by_wheel(1.0, 1e6), 8.0);
  EXPECT_DOUBLE_EQ(zoom_by_wheel(1.0, -1e6), 0.25);
}

TEST(ViewCamera, AScaledCameraProjectsEveryPointToScaleTimesItsPixel) {
  const Mesh& m = sphere();
  const Camera a = view_camera(m, sample_view(), Eigen::Vector2d(0.1, -0.05), 1.3, 320, 240);
  const Camera b = scaled_camera(a, 0.5);
  EXPECT_EQ(b.width, 160);
  EXPECT_EQ(b.height, 120);
  for (Eigen::Index v = 0; v < m.V.rows(); v += 7) {
    const Eigen::Vector3d p = m.V.row(v).cast<double>().transpose();
    EXPECT_LT((b.project(p) - 0.5 * a.project(p)).norm(), 1e-9);
  }
}

TEST(ViewCamera, TheOrbitTowardAnOrbitCameraIsThatOrbit) {
  // orbit_camera builds the camera from the angles; orbit_toward reads them back from its
  // viewing direction alone, for every up axis and both sides of the horizon.
  const Mesh& m = sphere();
  for (const UpAxis up : {UpAxis::PosY, UpAxis::PosZ, UpAxis::NegX}) {
    for (const double az : {-170.0, -30.0, 0.0, 45.0, 120.0}) {
      for (const double el : {-60.0, 0.0, 35.0}) {
        OrbitView v;
        v.up = up;
        v.azimuth_deg = az;
        v.elevation_deg = el;
        const OrbitView back = orbit_toward(view_camera(m, v, {0.2, 0.1}, 2.0, 200, 100), up);
        EXPECT_NEAR(back.azimuth_deg, az, 1e-6) << up_axis_name(up) << " " << az << " " << el;
        EXPECT_NEAR(back.elevation_deg, el, 1e-6) << up_axis_name(up) << " " << az << " " << el;
        EXPECT_EQ(back.up, up);
      }
    }
  }
  // Straight down the up axis: the elevation stops at 89°, as a drag keeps it.
  OrbitView top;
  top.elevation_deg = 90.0;
  EXPECT_NEAR(orbit_toward(view_camera(m, top, {0, 0}, 1.0, 64, 64), UpAxis::PosY).elevation_deg,
              89.0, 1e-9);
}
