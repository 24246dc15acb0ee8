#include "ui/ink_preview.hpp"
#include "ui/failure_report.hpp"

#include <QPainter>

#include "core/base/error.hpp"
#include "core/pipeline/physical_painting.hpp"
#include "core/pipeline/project_painting.hpp"
#include "core/planning/robot_paper.hpp"
#include "ui/image_convert.hpp"

namespace suiboku::ui {

InkPreview::InkPreview(Document& doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setMinimumSize(200, 200);
  connect(&doc_, &Document::strokes_changed, this, &InkPreview::show_document);
  render();
}

void InkPreview::set_arm(std::optional<QPointF> mm) {
  arm_mm_ = mm;
  update();
}

void InkPreview::set_physical(std::optional<Calibration> calibration, bool lead) {
  physical_ = std::move(calibration);
  choices_.lead_for_lag = lead;
  render();
}

void InkPreview::show_view(std::shared_ptr<const Project> view) {
  view_ = std::move(view);
  render();
}

void InkPreview::show_document() {
  view_.reset();
  render();
}

void InkPreview::render() {
  QElapsedTimer t;
  t.start();
  const Project& p = view_ ? *view_ : doc_.project();
  PaintingOptions o = painting_options(p, 100.0f);  // 787 px across the default 200 mm sheet
  std::vector<BrushStroke> strokes;
  problem_.clear();
  if (physical_ && !view_) {
    o.paper = robot_paper_layout(*physical_);
    o.dpi = 150.0f;
    problem_ = failure_of([&] {  // shown over the empty sheet
      strokes = physical_painting(p, *physical_, choices_, o.dpi).physical;
    });
  } else {
    strokes = painting_strokes(p);
  }
  if (!renderer_ || !(o.paper == options_.paper) || o.seed != options_.seed ||
      o.dpi != options_.dpi) {
    renderer_ = std::make_unique<InkRenderer>(o);
    options_ = o;
  }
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
  if (view_) {
    p.setPen(QColor(60, 60, 60));
    p.drawText(target.adjusted(12, 8, -12, -8), Qt::AlignTop | Qt::AlignLeft | Qt::TextWordWrap,
               tr("Preview of this view — Extract (Ctrl+E) keeps it"));
  }
  if (!problem_.isEmpty()) {
    p.setPen(QColor(120, 40, 30));
    p.drawText(target.adjusted(12, 12, -12, -12), Qt::AlignTop | Qt::TextWordWrap,
               tr("Not plannable on this calibration: %1").arg(problem_));
  }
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
