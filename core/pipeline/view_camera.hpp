// The viewpoint of an extraction, as the CLI's camera flags and the GUI's model view both give it:
// an orbit view around the mesh (core/view/camera.hpp) shifted and zoomed in the image plane, or
// a fixed camera read from a camera file. Also the model view's interaction math (orbit by a
// drag, pan by a drag, zoom by the wheel), so the GUI only forwards mouse deltas.
//
//   pan   the principal point's shift, a fraction of the image size (x of the width, y of the
//         height); (0, 0) is the framed view
//   zoom  the focal length over the framed one; 1 is the framed view
// view_camera(mesh, view, (0, 0), 1, w, h) equals orbit_camera(view, …, w, h) exactly, so the CLI
// (no pan, no zoom) and the GUI give the same camera for the same view.
#pragma once

#include <optional>

#include "core/mesh/mesh.hpp"
#include "core/view/camera.hpp"

namespace suiboku {

struct ViewRequest {
  std::optional<OrbitView> orbit = default_painting_view();  // recorded in the project when set
  Eigen::Vector2d pan = Eigen::Vector2d::Zero();             // see above
  double zoom = 1.0;
  int width = 1024, height = 1024;
  std::optional<Camera> camera;  // a fixed camera: used as is (its own size), no pan or zoom
  // The orbit's up axis is guessed from the mesh (guess_up_axis, core/view/up_axis.hpp) rather
  // than taken from `orbit`.
  bool guess_up = false;
};

struct ViewChoice {
  Camera camera;
  std::optional<OrbitView> orbit;
};

// The camera of an orbit view, pan and zoom at the given size.
Camera view_camera(const Mesh& mesh, const OrbitView& view, const Eigen::Vector2d& pan, double zoom,
                   int width, int height);
// The request's camera around `mesh`. Throws Error when it names neither an orbit nor a camera.
ViewChoice resolve_view(const Mesh& mesh, const ViewRequest& request);

// A fixed camera shown at another size: the image scaled by `scale` (focal length, principal
// point and size), so every point projects to `scale` times its pixel in the original.
Camera scaled_camera(const Camera& camera, double scale);
// The orbit about `up` that looks along `camera`'s viewing direction at the mesh's centre: the
// model view starts from it when the user moves a project's fixed camera, so the view turns from
// where it was instead of jumping to the default orbit. Framed, without pan or zoom; the
// elevation within ±89° as orbit_by_drag keeps it.
OrbitView orbit_toward(const Camera& camera, UpAxis up);

// Interaction: a drag of `drag_px` widget pixels turns the orbit (half a degree a pixel; the
// elevation stays within ±89°), a pan drag moves the image by the same share of a `view_px`-sized
// view, and a wheel turn of `wheel_delta` eighths of a degree zooms by 1.0015 a step within
// [0.25, 8].
void orbit_by_drag(OrbitView& view, const Eigen::Vector2d& drag_px);
Eigen::Vector2d pan_by_drag(const Eigen::Vector2d& pan, const Eigen::Vector2d& drag_px,
                            int view_px);
double zoom_by_wheel(double zoom, double wheel_delta);

}  // namespace suiboku
