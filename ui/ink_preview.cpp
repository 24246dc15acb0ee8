#include "ui/ink_preview.hpp"

#include <QPainter>

#include "core/pipeline/project_painting.hpp"
#include "ui/image_convert.hpp"

namespace suiboku::ui {

InkPreview::InkPreview(Document& doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setMinimumSize(200, 200);
  connect(&doc_, &Document::strokes_changed, this, &InkPreview::render);
  render();
}

void InkPreview::set_arm(std::optional<QPointF> mm) {
  arm_mm_ = mm;
  update();
}

void InkPreview::render() {
  QElapsedTimer t;
  t.start();
  const Project& p = doc_.project();
  const PaintingOptions o = painting_options(p, 100.0f);  // 787 px across the default 200 mm sheet
  if (!renderer_ || !(o.paper == options_.paper) || o.seed != options_.seed) {
    renderer_ = std::make_unique<InkRenderer>(o);
    options_ = o;
  }
  const auto strokes = painting_strokes(p);
  image_ = to_qimage(renderer_->render(strokes));
  render_ms_ = static_cast<double>(t.nsecsElapsed()) / 1e6;
  update();
  emit rendered();
}

void InkPreview::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(235, 235, 230));
  if (image_.isNull()) return;
  const QSizeF s = QSizeF(image_.size()).scaled(size(), Qt::KeepAspectRatio);
  const QRectF target(QPointF((width() - s.width()) / 2, (height() - s.height()) / 2), s);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(target, image_);
  if (arm_mm_) {
    const double k = target.width() / options_.paper.width_mm;
    const QPointF at = target.topLeft() + *arm_mm_ * k;
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(200, 30, 30), 2.0));
    p.drawEllipse(at, 6.0, 6.0);
    p.drawLine(at - QPointF(10, 0), at + QPointF(10, 0));
    p.drawLine(at - QPointF(0, 10), at + QPointF(0, 10));
  }
}

}  // namespace suiboku::ui
