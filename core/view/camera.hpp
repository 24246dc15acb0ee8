// Camera: a pinhole (perspective) or orthographic camera with an explicit world→camera transform,
// as OpenCV defines it: camera x right, y down, z forward (into the scene); pixel (0,0) is the
// top-left corner of the top-left pixel.
//
//   perspective:  u = cx + f·x/z,  v = cy + f·y/z   (f: focal length in pixels)
//   orthographic: u = cx + f·x,    v = cy + f·y     (f: pixels per world unit)
//
// An orbit view (azimuth, elevation, distance in bounding radii) around a mesh's bounding sphere
// gives one, and frame_to_fit() scales and centres it so the model fills the image with a margin.
// World up is the view's up axis (+y unless chosen); azimuth 0, elevation 0 looks at the model
// from its front (+z for y-up).
#pragma once

#include <Eigen/Geometry>

#include "core/base/types.hpp"
#include "core/view/up_axis.hpp"

namespace suiboku {

enum class Projection { Perspective, Orthographic };

struct Camera {
  Eigen::Matrix4d world_to_camera = Eigen::Matrix4d::Identity();  // rigid transform
  double focal_px = 1000.0;
  Eigen::Vector2d principal_px{512.0, 512.0};
  int width = 1024;
  int height = 1024;
  Projection projection = Projection::Perspective;

  Eigen::Vector3d to_camera(const Eigen::Vector3d& world) const {
    return world_to_camera.topLeftCorner<3, 3>() * world + world_to_camera.topRightCorner<3, 1>();
  }
  // Camera centre in world coordinates (for orthographic cameras: a point on the optical axis).
  Eigen::Vector3d eye() const;
  // Unit viewing direction (camera +z) in world coordinates.
  Eigen::Vector3d forward() const;
  // Pixel coordinates of a camera-space point (z must be > 0 for perspective).
  Eigen::Vector2d project_camera(const Eigen::Vector3d& c) const {
    const double s = projection == Projection::Perspective ? focal_px / c.z() : focal_px;
    return principal_px + s * c.head<2>();
  }
  Eigen::Vector2d project(const Eigen::Vector3d& world) const {
    return project_camera(to_camera(world));
  }
};

struct OrbitView {
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  double distance_radii = 4.0;  // eye distance from the bounding-sphere centre, in radii
  double fov_deg = 30.0;        // vertical field of view, when not framed to fit
  Projection projection = Projection::Perspective;
  // Framing: the model's projection fills the image less this fraction on each side.
  // A negative value keeps fov_deg as given (orthographic: the bounding sphere fills the height).
  double fit_margin = 0.05;
  // The model's up axis (core/view/up_axis.hpp): azimuth turns about it, elevation rises along it.
  UpAxis up = UpAxis::PosY;
};

// The view a painting starts from when none is given (`paint`, `lines`, `render` without
// --azimuth or --elevation; a mesh opened or its view reset in the editor): three-quarter, from
// slightly above. Straight from the front or the side a model flattens into its silhouette;
// turned 30° and raised 15° it shows its front and its side at once, and the lines that model
// its depth (a far leg, the edge of a frill, the fold of a neck) come into the drawing.
inline OrbitView default_painting_view() {
  OrbitView view;
  view.azimuth_deg = 30.0;
  view.elevation_deg = 15.0;
  return view;
}

// A camera on the orbit around a sphere (centre, radius), looking at its centre, the view's up
// axis up in the image.
// Framing uses `points` (e.g. the mesh vertices) when the view asks for it.
Camera orbit_camera(const OrbitView& view, const Eigen::Vector3f& center, float radius,
                    const RowMatrixX3f& points, int width, int height);

// Scales the focal length and moves the principal point so that the projections of `points`
// fill the image with `margin` (a fraction of each side) left free, centred.
void frame_to_fit(Camera& camera, const RowMatrixX3f& points, double margin);

}  // namespace suiboku
