#include "core/view/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace suiboku {

Eigen::Vector3d Camera::eye() const {
  const Eigen::Matrix3d R = world_to_camera.topLeftCorner<3, 3>();
  return -R.transpose() * world_to_camera.topRightCorner<3, 1>();
}

Eigen::Vector3d Camera::forward() const {
  return world_to_camera.block<1, 3>(2, 0).transpose().normalized();
}

Camera orbit_camera(const OrbitView& view, const Eigen::Vector3f& center, float radius,
                    const RowMatrixX3f& points, int width, int height) {
  const double az = view.azimuth_deg * std::numbers::pi / 180.0;
  const double el = view.elevation_deg * std::numbers::pi / 180.0;
  const Eigen::Vector3d c = center.cast<double>();
  const Eigen::Vector3d world_up = up_vector(view.up), front = front_vector(view.up);
  const Eigen::Vector3d right = world_up.cross(front);
  const Eigen::Vector3d toward_eye = std::cos(el) * std::sin(az) * right + std::sin(el) * world_up +
                                     std::cos(el) * std::cos(az) * front;
  const Eigen::Vector3d eye = c + view.distance_radii * radius * toward_eye;

  const Eigen::Vector3d z = -toward_eye;  // forward
  Eigen::Vector3d up = world_up;
  // Straight down the up axis: the front is up in the image.
  if (std::abs(z.dot(up)) > 0.999) up = z.dot(world_up) > 0 ? front : Eigen::Vector3d(-front);
  const Eigen::Vector3d x = z.cross(up).normalized();  // right
  const Eigen::Vector3d y = z.cross(x);                // down

  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.projection = view.projection;
  Eigen::Matrix3d R;
  R.row(0) = x.transpose();
  R.row(1) = y.transpose();
  R.row(2) = z.transpose();
  cam.world_to_camera.setIdentity();
  cam.world_to_camera.topLeftCorner<3, 3>() = R;
  cam.world_to_camera.topRightCorner<3, 1>() = -R * eye;
  cam.principal_px = Eigen::Vector2d(0.5 * width, 0.5 * height);
  if (view.projection == Projection::Perspective)
    cam.focal_px = 0.5 * height / std::tan(0.5 * view.fov_deg * std::numbers::pi / 180.0);
  else
    cam.focal_px = 0.5 * height / radius;
  if (view.fit_margin >= 0.0) frame_to_fit(cam, points, view.fit_margin);
  return cam;
}

void frame_to_fit(Camera& camera, const RowMatrixX3f& points, double margin) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Vector3d c = camera.to_camera(points.row(i).transpose().cast<double>());
    if (camera.projection == Projection::Perspective && c.z() <= 0.0) continue;
    const Eigen::Vector2d p = camera.project_camera(c);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (!(hi.x() > lo.x()) || !(hi.y() > lo.y())) return;
  const double s = std::min((1.0 - 2.0 * margin) * camera.width / (hi.x() - lo.x()),
                            (1.0 - 2.0 * margin) * camera.height / (hi.y() - lo.y()));
  // u' = c' + s(u − c): maps the box centre onto the image centre.
  const Eigen::Vector2d box_center = 0.5 * (lo + hi);
  const Eigen::Vector2d image_center(0.5 * camera.width, 0.5 * camera.height);
  camera.principal_px = image_center - s * (box_center - camera.principal_px);
  camera.focal_px *= s;
}

}  // namespace suiboku
