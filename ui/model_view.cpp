#include "ui/model_view.hpp"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>

#include "core/view/shading.hpp"
#include "ui/image_convert.hpp"

namespace suiboku::ui {

Camera view_camera(const Mesh& mesh, const OrbitView& view, const Eigen::Vector2d& pan, double zoom,
                   int w, int h) {
  Camera c = orbit_camera(view, mesh.center, mesh.radius, mesh.V, w, h);
  c.focal_px *= zoom;
  c.principal_px += Eigen::Vector2d(pan.x() * w, pan.y() * h);
  return c;
}

ModelView::ModelView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(160, 160);
}

void ModelView::set_mesh(std::shared_ptr<const Mesh> mesh) {
  mesh_ = std::move(mesh);
  render();
}

void ModelView::set_view(const OrbitView& view, const Eigen::Vector2d& pan, double zoom) {
  view_ = view;
  pan_ = pan;
  zoom_ = zoom;
  render();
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
  image_ = to_qimage(render_shaded(*mesh_, view_camera(*mesh_, view_, pan_, zoom_, s, s), o));
  render_ms_ = static_cast<double>(t.nsecsElapsed()) / 1e6;
  update();
}

void ModelView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  if (image_.isNull()) {
    p.drawText(rect(), Qt::AlignCenter, "Open a mesh");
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
  if (e->buttons() & Qt::LeftButton) {
    view_.azimuth_deg = std::fmod(view_.azimuth_deg - 0.5 * d.x(), 360.0);
    view_.elevation_deg = std::clamp(view_.elevation_deg + 0.5 * d.y(), -89.0, 89.0);
  } else if (e->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    const double s = std::max(1, std::min(width(), height()));
    pan_ += Eigen::Vector2d(d.x() / s, d.y() / s);
  } else {
    return;
  }
  render();
  emit view_changed();
}

void ModelView::wheelEvent(QWheelEvent* e) {
  zoom_ = std::clamp(zoom_ * std::pow(1.0015, e->angleDelta().y()), 0.25, 8.0);
  render();
  emit view_changed();
}

void ModelView::resizeEvent(QResizeEvent*) {
  render();
}

}  // namespace suiboku::ui
