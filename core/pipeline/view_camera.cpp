#include "core/pipeline/view_camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/base/error.hpp"

namespace suiboku {

Camera view_camera(const Mesh& mesh, const OrbitView& view, const Eigen::Vector2d& pan, double zoom,
                   int width, int height) {
  Camera c = orbit_camera(view, mesh.center, mesh.radius, mesh.V, width, height);
  c.focal_px *= zoom;
  c.principal_px += Eigen::Vector2d(pan.x() * width, pan.y() * height);
  return c;
}

ViewChoice resolve_view(const Mesh& mesh, const ViewRequest& r) {
  if (r.camera) return {*r.camera, r.orbit};
  if (!r.orbit) throw Error("the view names neither an orbit nor a camera");
  OrbitView orbit = *r.orbit;
  if (r.guess_up) orbit.up = guess_up_axis(mesh);
  return {view_camera(mesh, orbit, r.pan, r.zoom, r.width, r.height), orbit};
}

Camera scaled_camera(const Camera& camera, double scale) {
  Camera c = camera;
  c.focal_px *= scale;
  c.principal_px *= scale;
  c.width = std::max(1, static_cast<int>(std::lround(camera.width * scale)));
  c.height = std::max(1, static_cast<int>(std::lround(camera.height * scale)));
  return c;
}

OrbitView orbit_toward(const Camera& camera, UpAxis up) {
  // orbit_camera's eye direction: cos(el) sin(az) right + sin(el) up + cos(el) cos(az) front.
  const Eigen::Vector3d toward_eye = -camera.forward();
  const Eigen::Vector3d world_up = up_vector(up), front = front_vector(up);
  const Eigen::Vector3d right = world_up.cross(front);
  OrbitView v;
  v.up = up;
  v.projection = camera.projection;
  constexpr double kDeg = 180.0 / std::numbers::pi;
  v.elevation_deg =
      std::clamp(std::asin(std::clamp(toward_eye.dot(world_up), -1.0, 1.0)) * kDeg, -89.0, 89.0);
  v.azimuth_deg = std::atan2(toward_eye.dot(right), toward_eye.dot(front)) * kDeg;
  return v;
}

void orbit_by_drag(OrbitView& view, const Eigen::Vector2d& drag_px) {
  view.azimuth_deg = std::fmod(view.azimuth_deg - 0.5 * drag_px.x(), 360.0);
  view.elevation_deg = std::clamp(view.elevation_deg + 0.5 * drag_px.y(), -89.0, 89.0);
}

Eigen::Vector2d pan_by_drag(const Eigen::Vector2d& pan, const Eigen::Vector2d& drag_px,
                            int view_px) {
  return pan + drag_px / static_cast<double>(std::max(1, view_px));
}

double zoom_by_wheel(double zoom, double wheel_delta) {
  return std::clamp(zoom * std::pow(1.0015, wheel_delta), 0.25, 8.0);
}

}  // namespace suiboku
