// The live ink preview (paper §V.B, the editor's right half): the picked strokes painted with the
// ink model on the project's paper (core/ink/ink_painting.hpp), re-rendered whenever the strokes
// change — a few milliseconds, so on the UI thread. While the arm paints, its position (paper
// millimetres) is drawn over it. In its physical mode it shows instead what the
// calibrated arm will paint: the plan's moves through the calibrated brush's lag on the calibrated
// sheet (core/pipeline/physical_painting.hpp) — planned on every change, so tens of milliseconds.
// While the user chooses a viewpoint it shows the automatically selected painting of
// the model view's view instead (show_view, a coarse 512² painting that is not the document's),
// marked as such, until the document's strokes change (an edit, Extract) or show_document().
#pragma once

#include <QElapsedTimer>
#include <QWidget>
#include <memory>
#include <optional>

#include "core/ink/ink_painting.hpp"
#include "core/pipeline/project_program.hpp"
#include "core/robot/calibration.hpp"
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
  // As the arm with this calibration paints it (the handle led for the lag or not); nullopt: the
  // digital painting on the project's paper.
  void set_physical(std::optional<Calibration> calibration, bool lead = true);
  bool physical() const { return physical_.has_value(); }
  // The painting of a view that is not the document's (ViewSession::painting), shown until the
  // document's strokes change.
  void show_view(std::shared_ptr<const Project> view);
  void show_document();
  bool showing_view() const { return view_ != nullptr; }
  const std::shared_ptr<const Project>& view_painting() const { return view_; }
  // Why the physical preview shows an empty sheet ("" when it does not).
  const QString& physical_problem() const { return problem_; }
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
  std::optional<Calibration> physical_;
  PlanChoices choices_;
  QString problem_;
  std::shared_ptr<const Project> view_;
};

}  // namespace suiboku::ui
