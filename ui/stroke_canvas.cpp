#include "ui/stroke_canvas.hpp"

#include <QKeyEvent>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QWheelEvent>
#include <algorithm>

#include "core/strokes/ink_bridge.hpp"
#include "core/strokes/stroke_picking.hpp"
#include "ui/failure_report.hpp"
#include "ui/image_convert.hpp"

namespace suiboku::ui {
namespace {

constexpr float kHitPx = 6.0f;

// The action a click of a tool starts, as a failure names it.
QString tool_name(Tool t) {
  static const char* const names[] = {QT_TRANSLATE_NOOP("suiboku::ui::StrokeCanvas", "Select"),
                                      QT_TRANSLATE_NOOP("suiboku::ui::StrokeCanvas", "Pick"),
                                      QT_TRANSLATE_NOOP("suiboku::ui::StrokeCanvas", "Delete"),
                                      QT_TRANSLATE_NOOP("suiboku::ui::StrokeCanvas", "Merge"),
                                      QT_TRANSLATE_NOOP("suiboku::ui::StrokeCanvas", "Insert"),
                                      QT_TRANSLATE_NOOP("suiboku::ui::StrokeCanvas", "Extend")};
  return StrokeCanvas::tr(names[static_cast<int>(t)]);
}

QColor stroke_colour(const Stroke& s) {
  if (!s.picked)
    return s.region == Region::Inside ? QColor(70, 120, 230, 150) : QColor(150, 150, 150, 150);
  return QColor::fromHsv(static_cast<int>((s.id * 67) % 360), 200, 200);
}

}  // namespace

StrokeCanvas::StrokeCanvas(Document& doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(200, 200);
  connect(&doc_, &Document::strokes_changed, this, [this] {
    if (hovered_ && !doc_.strokes().find(*hovered_)) hovered_.reset();
    std::erase_if(selection_, [this](std::uint64_t id) {
      return std::none_of(doc_.strokes().strokes.begin(), doc_.strokes().strokes.end(),
                          [id](const Stroke& s) { return s.id == id; });
    });
    update();
  });
  connect(&doc_, &Document::layers_changed, this, [this] { set_layer(layer_); });
}

void StrokeCanvas::set_tool(Tool t) {
  tool_ = t;
  reset_gesture();
  update();
}

void StrokeCanvas::set_layer(Layer l) {
  layer_ = l;
  const Layers& ls = doc_.layers();
  const cv::Mat& m = l == Layer::Shaded       ? ls.shaded
                     : l == Layer::Rough      ? ls.rough
                     : l == Layer::Simplified ? ls.simplified
                                              : cv::Mat();
  layer_image_ = to_qimage(m);
  update();
}

void StrokeCanvas::clear_selection() {
  selection_.clear();
  emit selection_changed();
  update();
}

QSizeF StrokeCanvas::image_size() const {
  const Camera& c = doc_.project().camera;
  return {static_cast<double>(std::max(c.width, 1)), static_cast<double>(std::max(c.height, 1))};
}

double StrokeCanvas::scale() const {
  const QSizeF s = image_size();
  return zoom_ * std::min(width() / s.width(), height() / s.height());
}

QPointF StrokeCanvas::origin() const {
  const QSizeF s = image_size() * scale();
  return QPointF((width() - s.width()) / 2.0, (height() - s.height()) / 2.0) + pan_;
}

QPointF StrokeCanvas::to_widget(const Eigen::Vector2f& p) const {
  return origin() + QPointF(p.x(), p.y()) * scale();
}

Eigen::Vector2f StrokeCanvas::to_image(const QPointF& w) const {
  const QPointF p = (w - origin()) / scale();
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

std::optional<std::uint64_t> StrokeCanvas::hit(const QPointF& w) const {
  return preferred_hit(doc_.strokes(), to_image(w), kHitPx / static_cast<float>(scale()));
}

Eigen::Vector2f StrokeCanvas::snapped(const Eigen::Vector2f& p) const {
  return snap_to_points(doc_.project().polylines, p, kHitPx / static_cast<float>(scale()));
}

void StrokeCanvas::reset_gesture() {
  first_.reset();
  points_.clear();
}

void StrokeCanvas::finish_points() {
  guarded(this, tool_ == Tool::Insert ? tr("Insert") : tr("Extend"), [&] {
    if (tool_ == Tool::Insert && points_.size() >= 2) {
      Polyline2D shape{points_, false};
      doc_.push_edit(edit_insert(doc_.strokes(), shape, doc_.project().options.thickness,
                                 doc_.project().options.style));
    } else if (tool_ == Tool::Extend && first_ && !points_.empty()) {
      doc_.push_edit(edit_extend(doc_.strokes(), *first_, points_, extend_at_end_));
    }
  });
  reset_gesture();
  update();
}

void StrokeCanvas::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::MiddleButton) {
    pan_from_ = e->position() - pan_;
    return;
  }
  if (e->button() != Qt::LeftButton) return;
  const QPointF at = e->position();
  const auto id = hit(at);
  const bool done = guarded(this, tool_name(tool_), [&] {
    switch (tool_) {
      case Tool::Select:
        if (!(e->modifiers() & Qt::ShiftModifier)) selection_.clear();
        if (id && !selection_.erase(*id)) selection_.insert(*id);
        emit selection_changed();
        break;
      case Tool::Pick:
        if (id) {
          const auto& all = doc_.strokes().strokes;
          const auto it =
              std::find_if(all.begin(), all.end(), [&](const Stroke& s) { return s.id == *id; });
          doc_.push_edit(edit_set_picked(doc_.strokes(), {*id}, !it->picked));
        }
        break;
      case Tool::Delete:
        if (id) doc_.push_edit(edit_delete(doc_.strokes(), {*id}));
        break;
      case Tool::Merge:
        if (!id) break;
        if (!first_) {
          first_ = id;
          emit message(tr("Merge: now click the stroke to join to it"));
        } else if (*first_ != *id) {
          const std::uint64_t a = *first_;
          first_.reset();
          merge(a, *id, e->modifiers() & Qt::ShiftModifier);
        }
        break;
      case Tool::Insert:
        points_.push_back(snapped(to_image(at)));
        break;
      case Tool::Extend:
        if (!first_) {
          if (!id) break;
          first_ = id;
          const auto& all = doc_.strokes().strokes;
          const Stroke& s =
              *std::find_if(all.begin(), all.end(), [&](const Stroke& k) { return k.id == *id; });
          const Eigen::Vector2f p = to_image(at);
          extend_at_end_ =
              (s.shape.points.back() - p).norm() <= (s.shape.points.front() - p).norm();
          emit message(tr("Extend: click the new points, Enter to finish"));
        } else {
          points_.push_back(snapped(to_image(at)));
        }
        break;
    }
  });
  if (!done) first_.reset();
  update();
}

const cv::Mat& StrokeCanvas::ink() const {
  const Layers& ls = doc_.layers();
  return ls.simplified.empty() ? ls.rough : ls.simplified;
}

void StrokeCanvas::merge(std::uint64_t a, std::uint64_t b, bool straight) {
  std::vector<Eigen::Vector2f> path;
  if (!straight) {
    const auto [from, to] = merge_ends(doc_.strokes(), a, b);
    const cv::Mat& drawing = ink();
    std::optional<std::vector<Eigen::Vector2f>> found;
    if (!drawing.empty()) found = ink_bridge(drawing, from, to);
    if (found) {
      path = std::move(*found);
    } else if (!ask_straight_bridge()) {
      emit message(tr("Merge cancelled: no ink joins the two strokes"));
      return;
    }
  }
  doc_.push_edit(edit_merge(doc_.strokes(), a, b, path));
}

bool StrokeCanvas::ask_straight_bridge() {
  QMessageBox box(QMessageBox::Question, tr("Merge"),
                  tr("No line of the drawing joins these two strokes: the bridge would cross "
                     "blank paper."),
                  QMessageBox::Cancel, this);
  box.setObjectName("straight_bridge");
  box.setInformativeText(
      tr("Join them with a straight bridge? (Shift+click merges straight "
         "without asking.)"));
  QPushButton* straight = box.addButton(tr("Straight bridge"), QMessageBox::AcceptRole);
  straight->setObjectName("straight_bridge_button");
  box.setDefaultButton(QMessageBox::Cancel);
  box.exec();
  return box.clickedButton() == straight;
}

void StrokeCanvas::mouseMoveEvent(QMouseEvent* e) {
  if (pan_from_) {
    pan_ = e->position() - *pan_from_;
    update();
    return;
  }
  set_hovered(hit(e->position()));
}

void StrokeCanvas::leaveEvent(QEvent*) {
  set_hovered(std::nullopt);
}

void StrokeCanvas::set_hovered(std::optional<std::uint64_t> id) {
  if (id == hovered_) return;
  hovered_ = id;
  update();
  const Stroke* s = id ? doc_.strokes().find(*id) : nullptr;
  if (!s) return;
  emit message(tr("Stroke %1: %2 px, %3, %4")
                   .arg(s->id)
                   .arg(static_cast<double>(polyline_length(s->shape)), 0, 'f', 0)
                   .arg(s->region == Region::Outside ? tr("outside") : tr("inside"))
                   .arg(s->picked ? tr("picked") : tr("not picked")));
}

void StrokeCanvas::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() == Qt::MiddleButton) pan_from_.reset();
}

void StrokeCanvas::mouseDoubleClickEvent(QMouseEvent* e) {
  if (tool_ == Tool::Insert || tool_ == Tool::Extend) {
    mousePressEvent(e);  // the double-click's point counts
    finish_points();
  }
}

void StrokeCanvas::keyPressEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_Return || e->key() == Qt::Key_Enter) {
    finish_points();
  } else if (e->key() == Qt::Key_Escape) {
    reset_gesture();
    update();
  } else {
    QWidget::keyPressEvent(e);
  }
}

void StrokeCanvas::zoom_by(double factor) {
  const QPointF centre(width() / 2.0, height() / 2.0);
  const Eigen::Vector2f under = to_image(centre);
  zoom_ = std::clamp(zoom_ * factor, 0.2, 40.0);
  pan_ += centre - to_widget(under);
  update();
}

void StrokeCanvas::fit() {
  zoom_ = 1.0;
  pan_ = {};
  update();
}

void StrokeCanvas::wheelEvent(QWheelEvent* e) {
  const Eigen::Vector2f under = to_image(e->position());
  zoom_ = std::clamp(zoom_ * std::pow(1.0015, e->angleDelta().y()), 0.2, 40.0);
  pan_ += e->position() - to_widget(under);  // keep the point under the cursor
  update();
}

void StrokeCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(250, 250, 248));
  const double s = scale();
  const QRectF image(origin(), image_size() * s);
  p.fillRect(image, Qt::white);
  if (!layer_image_.isNull()) {
    p.setOpacity(0.45);
    p.drawImage(image, layer_image_);
    p.setOpacity(1.0);
  }
  p.setRenderHint(QPainter::Antialiasing);
  const auto path_of = [&](const std::vector<Eigen::Vector2f>& pts, bool closed) {
    QPainterPath path;
    for (std::size_t i = 0; i < pts.size(); ++i)
      i ? path.lineTo(to_widget(pts[i])) : path.moveTo(to_widget(pts[i]));
    if (closed) path.closeSubpath();
    return path;
  };
  for (const Stroke& k : doc_.strokes().strokes) {
    const QPainterPath path = path_of(k.shape.points, k.shape.closed);
    if (selection_.count(k.id) || (first_ && *first_ == k.id)) {
      p.setPen(QPen(QColor(255, 200, 0), 7.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
      p.drawPath(path);
    } else if (hovered_ && *hovered_ == k.id) {
      p.setPen(QPen(QColor(90, 200, 255, 170), 6.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
      p.drawPath(path);
    }
    p.setPen(
        QPen(stroke_colour(k), k.picked ? 2.5 : 1.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPath(path);
  }
  if (!points_.empty()) {
    p.setPen(QPen(QColor(220, 40, 40), 2.0, Qt::DashLine));
    p.drawPath(path_of(points_, false));
    for (const auto& q : points_) p.drawEllipse(to_widget(q), 3.0, 3.0);
  }
}

}  // namespace suiboku::ui
