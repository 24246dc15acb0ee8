#include "ui/model_view.hpp"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>

#include "core/pipeline/view_camera.hpp"
#include "core/view/shading.hpp"
#include "ui/image_convert.hpp"

namespace suiboku::ui {

ModelView::ModelView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(160, 160);
}

void ModelView::set_mesh(std::shared_ptr<const Mesh> mesh) {
  mesh_ = std::move(mesh);
  render();
}

void ModelView::set_view(const OrbitView& view, const Eigen::Vector2d& pan, double zoom) {
  fixed_.reset();
  view_ = view;
  pan_ = pan;
  zoom_ = zoom;
  render();
}

void ModelView::set_camera(const Camera& camera) {
  fixed_ = camera;
  view_ = orbit_toward(camera, view_.up);
  pan_ = Eigen::Vector2d::Zero();
  zoom_ = 1.0;
  render();
}

void ModelView::leave_fixed_camera() {
  fixed_.reset();  // view_ already looks the fixed camera's way
}

void ModelView::render() {
  if (!mesh_) {
    image_ = {};
    update();
    return;
  }
  QElapsedTimer t;
  t.start();
  const int s = std::max(64, std::min(width(), height()));
  ShadingOptions o;
  o.supersample = 1;  // interactive: the extraction renders its own at full quality
  const Camera camera =
      fixed_
          ? scaled_camera(*fixed_, s / static_cast<double>(std::max(fixed_->width, fixed_->height)))
          : view_camera(*mesh_, view_, pan_, zoom_, s, s);
  image_ = to_qimage(render_shaded(*mesh_, camera, o));
  render_ms_ = static_cast<double>(t.nsecsElapsed()) / 1e6;
  update();
}

void ModelView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  if (image_.isNull()) {
    p.drawText(rect(), Qt::AlignCenter, tr("Open a mesh"));
    return;
  }
  const QSizeF s = QSizeF(image_.size()).scaled(size(), Qt::KeepAspectRatio);
  p.drawImage(QRectF(QPointF((width() - s.width()) / 2, (height() - s.height()) / 2), s), image_);
}

void ModelView::mousePressEvent(QMouseEvent* e) {
  last_ = e->position();
}

void ModelView::mouseMoveEvent(QMouseEvent* e) {
  const QPointF d = e->position() - last_;
  last_ = e->position();
  const Eigen::Vector2d drag(d.x(), d.y());
  if (e->buttons() & (Qt::LeftButton | Qt::RightButton | Qt::MiddleButton)) leave_fixed_camera();
  if (e->buttons() & Qt::LeftButton) {
    orbit_by_drag(view_, drag);
  } else if (e->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    pan_ = pan_by_drag(pan_, drag, std::min(width(), height()));
  } else {
    return;
  }
  render();
  emit view_changed();
}

void ModelView::wheelEvent(QWheelEvent* e) {
  leave_fixed_camera();
  zoom_ = zoom_by_wheel(zoom_, e->angleDelta().y());
  render();
  emit view_changed();
}

void ModelView::resizeEvent(QResizeEvent*) {
  render();
}

}  // namespace suiboku::ui
