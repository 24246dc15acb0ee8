#include "ui/painting_summary.hpp"

#include <cmath>

#include "core/pipeline/project_painting.hpp"

namespace suiboku::ui {

PaintingSummary::PaintingSummary(Document& doc, QWidget* parent) : QLabel(parent), doc_(doc) {
  setObjectName("painting_summary");
  setAlignment(Qt::AlignCenter);
  setWordWrap(true);
  setToolTip(tr("The painting's picked strokes on the paper, as suiboku-cli info prints them"));
  connect(&doc_, &Document::strokes_changed, this, &PaintingSummary::refresh);
  connect(&doc_, &Document::file_changed, this, &PaintingSummary::refresh);
  refresh();
}

void PaintingSummary::refresh() {
  const Project& p = doc_.project();
  if (p.strokes.strokes.empty()) {
    setText(tr("No strokes yet"));
    return;
  }
  const PainterStatisticsOptions o;
  const PainterStatistics st = painting_statistics(p, o);
  setText(tr("%1 strokes (%2 outside, %3 inside) · median %4 mm, total %5 mm · %6 % under %7 mm "
             "· %8 side by side")
              .arg(st.picked)
              .arg(st.outside)
              .arg(st.inside)
              .arg(std::lround(st.median_mm))
              .arg(std::lround(st.total_mm))
              .arg(std::lround(100.0f * st.short_share))
              .arg(static_cast<double>(o.short_mm))
              .arg(st.side_by_side_pairs));
}

}  // namespace suiboku::ui
