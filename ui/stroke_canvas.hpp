// The stroke editor's canvas (paper §V.A, Fig. 8): a layer of the extraction (shaded model, rough
// or simplified drawing) under the strokes — picked ones in colour, unpicked outside ones grey,
// inside ones blue — with the tools as mouse gestures that push core edits
// (core/strokes/stroke_edits.hpp) through the Document:
//   Select  click a stroke (Shift: add / remove)      Pick    click: pick / unpick
//   Delete  click a stroke                            Merge   click two strokes
// Merge bridges the gap along the drawing's ink (core/strokes/ink_bridge.hpp, on the simplified
// drawing, else the rough one); where no ink joins them it asks for a straight bridge or
// cancels; Shift+click on the second stroke merges straight without asking.
//   Insert  click points (snapped to the model's lines within 6 px), Enter or double-click ends
//   Extend  click a stroke near the end to grow, then points; Enter or double-click ends
// Wheel zooms about the cursor, the middle button pans. Image pixels are the project camera's.
#pragma once

#include <QWidget>
#include <optional>
#include <set>

#include "ui/document.hpp"

namespace suiboku::ui {

enum class Tool { Select, Pick, Delete, Merge, Insert, Extend };
enum class Layer { None, Shaded, Rough, Simplified };

class StrokeCanvas : public QWidget {
  Q_OBJECT

 public:
  explicit StrokeCanvas(Document& doc, QWidget* parent = nullptr);
  void set_tool(Tool tool);
  Tool tool() const { return tool_; }
  void set_layer(Layer layer);
  const std::set<std::uint64_t>& selection() const { return selection_; }
  // View → Zoom in / out (about the centre) and Fit (the whole image in the pane, centred; also
  // on every new mesh). zoom() is 1 when fitted.
  void zoom_by(double factor);
  void fit();
  double zoom() const { return zoom_; }
  // The stroke under the cursor (core/strokes/stroke_picking.hpp: picked and long strokes over
  // specks, within a few screen pixels): highlighted, told in the status bar, what a click takes.
  std::optional<std::uint64_t> hovered() const { return hovered_; }
  void clear_selection();
  // Image pixels ↔ widget coordinates (for tests and the robot overlay).
  QPointF to_widget(const Eigen::Vector2f& image_px) const;
  Eigen::Vector2f to_image(const QPointF& widget) const;
  QSize sizeHint() const override { return {640, 640}; }

 signals:
  void message(const QString& text);
  void selection_changed();

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void keyPressEvent(QKeyEvent*) override;
  void leaveEvent(QEvent*) override;

 private:
  std::optional<std::uint64_t> hit(const QPointF& widget) const;
  Eigen::Vector2f snapped(const Eigen::Vector2f& image_px) const;
  void finish_points();
  // Merge a into b: along the ink, or straight (asked when no ink joins them).
  void merge(std::uint64_t a, std::uint64_t b, bool straight);
  bool ask_straight_bridge();
  const cv::Mat& ink() const;
  void reset_gesture();
  QSizeF image_size() const;
  double scale() const;
  QPointF origin() const;

  Document& doc_;
  Tool tool_ = Tool::Pick;
  Layer layer_ = Layer::Shaded;
  QImage layer_image_;
  std::set<std::uint64_t> selection_;
  std::optional<std::uint64_t> first_;  // Merge: the first stroke; Extend: the stroke grown
  bool extend_at_end_ = true;
  std::vector<Eigen::Vector2f> points_;  // Insert / Extend: the points so far
  double zoom_ = 1.0;
  QPointF pan_;
  std::optional<QPointF> pan_from_;
  std::optional<std::uint64_t> hovered_;
  void set_hovered(std::optional<std::uint64_t> id);
};

}  // namespace suiboku::ui
