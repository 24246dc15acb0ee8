// The live ink preview (paper §V.B, the editor's right half): the picked strokes painted with the
// ink model on the project's paper (core/ink/ink_painting.hpp), re-rendered whenever the strokes
// change — a few milliseconds, so on the UI thread. While the arm paints, its position (paper
// millimetres) is drawn over it.
#pragma once

#include <QElapsedTimer>
#include <QWidget>
#include <memory>
#include <optional>

#include "core/ink/ink_painting.hpp"
#include "ui/document.hpp"

namespace suiboku::ui {

class InkPreview : public QWidget {
  Q_OBJECT

 public:
  explicit InkPreview(Document& doc, QWidget* parent = nullptr);
  const QImage& image() const { return image_; }
  double last_render_ms() const { return render_ms_; }
  // The brush over the paper (mm), or nothing.
  void set_arm(std::optional<QPointF> paper_mm);
  const std::optional<QPointF>& arm() const { return arm_mm_; }
  QSize sizeHint() const override { return {640, 640}; }

 signals:
  void rendered();

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  void render();
  Document& doc_;
  std::unique_ptr<InkRenderer> renderer_;
  PaintingOptions options_;
  QImage image_;
  double render_ms_ = 0.0;
  std::optional<QPointF> arm_mm_;
};

}  // namespace suiboku::ui
