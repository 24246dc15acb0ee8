#include "core/view/up_axis.hpp"

#include <gtest/gtest.h>

#include "core/mesh/mesh_io.hpp"
#include "core/view/camera.hpp"

using namespace suiboku;

namespace {

// The same model stored z-up: (x, y, z) → (x, −z, y), so its old +y points along +z.
Mesh stored_z_up(const Mesh& m) {
  RowMatrixX3f V(m.V.rows(), 3);
  V.col(0) = m.V.col(0);
  V.col(1) = -m.V.col(2);
  V.col(2) = m.V.col(1);
  return build_mesh(V, m.F, "z-up copy");
}

Mesh shipped(const char* name) {
  return load_mesh(std::string(SUIBOKU_MODELS_DIR) + "/" + name);
}

}  // namespace

TEST(UpAxis, NamesRoundTripAndVectorsAreRightAngled) {
  for (int i = 0; i < 6; ++i) {
    const auto up = static_cast<UpAxis>(i);
    EXPECT_EQ(parse_up_axis(up_axis_name(up)), up);
    EXPECT_DOUBLE_EQ(up_vector(up).norm(), 1.0);
    EXPECT_DOUBLE_EQ(up_vector(up).dot(front_vector(up)), 0.0);
  }
  EXPECT_FALSE(parse_up_axis("up").has_value());
  EXPECT_EQ(up_vector(UpAxis::NegZ), Eigen::Vector3d(0, 0, -1));
}

TEST(UpAxis, ModelsStoredYUpAreGuessedYUp) {
  for (const char* name : {"bunny.ply", "teapot.ply", "elephant.ply"})
    EXPECT_EQ(guess_up_axis(shipped(name)), UpAxis::PosY) << name;
}

TEST(UpAxis, TheSameModelsStoredZUpAreGuessedZUp) {
  for (const char* name : {"bunny.ply", "teapot.ply", "elephant.ply"}) {
    const Mesh m = shipped(name);
    const Mesh z = stored_z_up(m);
    EXPECT_EQ(guess_up_axis(z), UpAxis::PosZ) << name;
    // The base spreads wider across the up axis than the side the model would lie on.
    EXPECT_GT(base_support(m.V, UpAxis::PosY, 0.03f), base_support(m.V, UpAxis::PosZ, 0.03f))
        << name;
  }
}

TEST(UpAxis, AZUpModelIsFramedUprightLikeItsYUpOriginal) {
  const Mesh m = shipped("elephant.ply");
  const Mesh z = stored_z_up(m);
  OrbitView y_view, z_view;
  y_view.azimuth_deg = z_view.azimuth_deg = 30.0;
  y_view.elevation_deg = z_view.elevation_deg = 15.0;
  z_view.up = guess_up_axis(z);
  const Camera a = orbit_camera(y_view, m.center, m.radius, m.V, 512, 512);
  const Camera b = orbit_camera(z_view, z.center, z.radius, z.V, 512, 512);
  // Every point lands on the same pixel: the z-up copy is seen from the side, upright.
  const auto rotated = [](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(p.x(), -p.z(), p.y());
  };
  for (Eigen::Index i = 0; i < m.V.rows(); i += 97) {
    const Eigen::Vector3d p = m.V.row(i).cast<double>().transpose();
    EXPECT_LT((a.project(p) - b.project(rotated(p))).norm(), 0.5) << i;
  }
  // Seen with the y-up default instead, it would be seen from above: the pictures differ.
  const Camera from_above = orbit_camera(y_view, z.center, z.radius, z.V, 512, 512);
  const Eigen::Vector3d top = m.V.row(0).cast<double>().transpose();
  EXPECT_GT((a.project(top) - from_above.project(rotated(top))).norm(), 5.0);
}
