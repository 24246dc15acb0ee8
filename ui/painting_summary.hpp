// The painter's statistics under the ink preview (issue "strokes a painter would draw", item 7):
// how many strokes the painting draws (outside / inside), their median and total length on the
// paper, the share shorter than 10 mm and the pairs running side by side — the numbers
// `suiboku-cli info` prints, from core (core/pipeline/project_painting.hpp), kept current as the
// strokes change.
#pragma once

#include <QLabel>

#include "ui/document.hpp"

namespace suiboku::ui {

class PaintingSummary : public QLabel {
  Q_OBJECT

 public:
  explicit PaintingSummary(Document& doc, QWidget* parent = nullptr);
  void refresh();

 private:
  Document& doc_;
};

}  // namespace suiboku::ui
