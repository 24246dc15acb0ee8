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
  overlay_.reset();  // another mesh's lines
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
  ShadingOptions o;
  o.supersample = 1;  // interactive: the extraction renders its own at full quality
  image_ = to_qimage(render_shaded(*mesh_, camera(), o));
  render_ms_ = static_cast<double>(t.nsecsElapsed()) / 1e6;
  update();
  emit rendered();
}

Camera ModelView::camera() const {
  const int s = std::max(64, std::min(width(), height()));
  if (fixed_)
    return scaled_camera(*fixed_, s / static_cast<double>(std::max(fixed_->width, fixed_->height)));
  return mesh_ ? view_camera(*mesh_, view_, pan_, zoom_, s, s) : Camera{};
}

void ModelView::set_overlay(std::shared_ptr<const LineSet> lines, const Camera& camera) {
  overlay_ = std::move(lines);
  overlay_width_ = camera.width;
  ++overlay_count_;
  update();
}

namespace {

QPen overlay_pen(LineType type) {
  switch (type) {
    case LineType::Contour:
      return QPen(QColor(20, 20, 20), 1.6);
    case LineType::Suggestive:
      return QPen(QColor(30, 90, 200), 1.2);
    case LineType::ApparentRidge:
      return QPen(QColor(200, 50, 40), 1.2);
    default:
      return QPen(QColor(110, 110, 110), 1.0);
  }
}

}  // namespace

void ModelView::draw_overlay(QPainter& p, const QRectF& target) const {
  if (!overlay_ || overlay_width_ != image_.width()) return;
  const double k = target.width() / image_.width();
  p.setRenderHint(QPainter::Antialiasing);
  for (const Polyline& line : overlay_->polylines) {
    QPolygonF poly;
    poly.reserve(static_cast<int>(line.image.size()) + 1);
    for (const Eigen::Vector2f& q : line.image)
      poly.append(target.topLeft() + QPointF(q.x(), q.y()) * k);
    if (line.closed && !poly.isEmpty()) poly.append(poly.front());
    p.setPen(overlay_pen(line.type));
    p.drawPolyline(poly);
  }
}

void ModelView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  if (image_.isNull()) {
    p.drawText(rect(), Qt::AlignCenter, tr("Open a mesh"));
    return;
  }
  const QSizeF s = QSizeF(image_.size()).scaled(size(), Qt::KeepAspectRatio);
  const QRectF target(QPointF((width() - s.width()) / 2, (height() - s.height()) / 2), s);
  p.drawImage(target, image_);
  draw_overlay(p, target);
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
