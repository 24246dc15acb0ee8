#include "core/view/depth_buffer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <opencv2/core/utility.hpp>

#include "core/mesh/mesh_io.hpp"
#include "core/mesh/subdivision.hpp"

#include "tests/support/shapes.hpp"

using namespace suiboku;

namespace {

Camera front_camera(const Mesh& m, Projection projection) {
  OrbitView v;
  v.projection = projection;
  return orbit_camera(v, m.center, m.radius, m.V, 160, 120);
}

}  // namespace

TEST(DepthBuffer, TheNearestSurfaceOfASphereAtTheImageCentre) {
  const Mesh sphere = test::make_icosphere(4, 1.0f);
  const Camera cam = front_camera(sphere, Projection::Perspective);
  const DepthBuffer d = rasterize_depth(sphere, cam);
  ASSERT_EQ(d.width, 160);
  ASSERT_EQ(d.height, 120);
  EXPECT_EQ(d.face_offset.size(), static_cast<std::size_t>(sphere.num_faces()));
  // By another route: the eye's distance to the centre less the radius (the tessellation lies
  // just inside the sphere).
  const double expected = (cam.eye() - sphere.center.cast<double>()).norm() - 1.0;
  const int centre =
      d.index(static_cast<int>(cam.principal_px.x()), static_cast<int>(cam.principal_px.y()));
  EXPECT_GE(d.depth_at(centre), expected - 1e-4);
  EXPECT_LT(d.depth_at(centre), expected + 0.01);
  EXPECT_GE(d.face[static_cast<std::size_t>(centre)], 0);
  // The corners see nothing.
  EXPECT_EQ(d.face[0], -1);
  EXPECT_TRUE(std::isinf(d.depth_at(0)));
  // Reusing a buffer gives the same picture.
  DepthBuffer reused = rasterize_depth(test::make_cube(1.0f), cam);
  rasterize_depth(sphere, cam, {}, reused);
  EXPECT_EQ(reused.face, d.face);
  EXPECT_EQ(reused.nearness, d.nearness);
}

TEST(DepthBuffer, ProjectedVerticesAreTheCamerasProjection) {
  const Mesh cube = test::make_cube(1.0f, 2);
  const Camera cam = front_camera(cube, Projection::Orthographic);
  const ProjectedVertices pv = project_vertices(cube, cam);
  ASSERT_EQ(pv.pixel.size(), static_cast<std::size_t>(cube.num_vertices()));
  for (int i = 0; i < cube.num_vertices(); ++i) {
    const Eigen::Vector3d w = cube.V.row(i).cast<double>().transpose();
    EXPECT_LT((pv.pixel[static_cast<std::size_t>(i)].cast<double>() - cam.project(w)).norm(), 1e-3);
    EXPECT_LT((pv.camera[static_cast<std::size_t>(i)].cast<double>() - cam.to_camera(w)).norm(),
              1e-4);
  }
}

// On big meshes (the subdivided bunny, 301,632 faces) faces are set up in chunks and the image
// scanned in bands of rows over the cores: the buffer is bit for bit the one-thread buffer, for
// any number of bands, perspective and orthographic.
TEST(DepthBuffer, BigMeshBufferIsTheSameOnOneThreadAndOnMany) {
  const Mesh m = subdivide_loop(load_mesh(std::filesystem::path(SUIBOKU_MODELS_DIR) / "bunny.ply"));
  ASSERT_GT(m.num_faces(), 300000);
  const int saved = cv::getNumThreads();
  for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
    OrbitView view;
    view.projection = p;
    view.azimuth_deg = 30.0;
    const Camera cam = orbit_camera(view, m.center, m.radius, m.V, 1024, 1000);
    cv::setNumThreads(1);
    const DepthBuffer serial = rasterize_depth(m, cam);
    DepthBuffer reused;
    for (int threads : {2, 3, 7}) {
      cv::setNumThreads(threads);
      rasterize_depth(m, cam, {}, reused);
      EXPECT_EQ(reused.face, serial.face) << threads;
      EXPECT_EQ(reused.nearness, serial.nearness) << threads;
      EXPECT_EQ(reused.face_offset, serial.face_offset) << threads;
    }
    EXPECT_GT(std::count_if(serial.face.begin(), serial.face.end(), [](int f) { return f >= 0; }),
              100000);
  }
  cv::setNumThreads(saved);
}
