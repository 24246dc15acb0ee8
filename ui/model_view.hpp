// The 3D model view: the mesh shaded on the CPU (core/view/shading.hpp — so it works under Xvfb and
// the offscreen platform), orbited with the left button (azimuth, elevation), zoomed with the
// wheel, panned with the right or middle button; the camera and the interaction math are core's
// (core/pipeline/view_camera.hpp). The viewpoint it shows is what Extract uses.
//   view()  the orbit; pan() the image-plane shift (a fraction of the image size); zoom() the
//           focal length over the framed one
// A project's fixed camera (set_camera) is shown as it is until the user orbits, pans or zooms;
// the orbit then starts from the one looking the same way (orbit_toward).
// Over the shading it draws the view's visible line drawing (set_overlay, computed elsewhere off
// the UI thread for camera()): occluding contours black, suggestive contours blue, apparent ridges
// red, boundaries and creases grey; an overlay for another image size is not drawn.
#pragma once

#include <QPainter>
#include <QWidget>
#include <memory>
#include <optional>

#include "core/lines/line_types.hpp"
#include "core/mesh/mesh.hpp"
#include "core/view/camera.hpp"

namespace suiboku::ui {

class ModelView : public QWidget {
  Q_OBJECT

 public:
  explicit ModelView(QWidget* parent = nullptr);
  void set_mesh(std::shared_ptr<const Mesh> mesh);
  void set_view(const OrbitView& view, const Eigen::Vector2d& pan = Eigen::Vector2d::Zero(),
                double zoom = 1.0);
  // Shows `camera` (its aspect, scaled to the widget) until the view is moved.
  void set_camera(const Camera& camera);
  const std::optional<Camera>& fixed_camera() const { return fixed_; }
  const OrbitView& view() const { return view_; }
  const Eigen::Vector2d& pan() const { return pan_; }
  double zoom() const { return zoom_; }
  bool has_mesh() const { return mesh_ != nullptr; }
  const Mesh* mesh_ptr() const { return mesh_.get(); }
  // The camera the shading is rendered with (the widget's square, a fixed camera scaled to it).
  Camera camera() const;
  void set_overlay(std::shared_ptr<const LineSet> lines, const Camera& camera);
  const std::shared_ptr<const LineSet>& overlay() const { return overlay_; }
  // How many overlays were set since the view was made (tests and benchmarks wait on it).
  int overlay_count() const { return overlay_count_; }
  double last_render_ms() const { return render_ms_; }
  QSize sizeHint() const override { return {384, 384}; }

 signals:
  void view_changed();  // by the user (drag, wheel)
  void rendered();      // the shading was rendered anew (any change of mesh, view or size)

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void resizeEvent(QResizeEvent*) override;

 private:
  void render();
  void draw_overlay(QPainter& p, const QRectF& target) const;
  void leave_fixed_camera();
  std::shared_ptr<const Mesh> mesh_;
  OrbitView view_;
  std::optional<Camera> fixed_;
  Eigen::Vector2d pan_ = Eigen::Vector2d::Zero();
  double zoom_ = 1.0;
  QImage image_;
  QPointF last_;
  double render_ms_ = 0.0;
  std::shared_ptr<const LineSet> overlay_;
  int overlay_width_ = 0, overlay_count_ = 0;
};

}  // namespace suiboku::ui
