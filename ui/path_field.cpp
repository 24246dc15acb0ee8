#include "ui/path_field.hpp"

#include <QPainter>
#include <QStyle>
#include <QStyleOptionFrame>
#include <algorithm>

namespace suiboku::ui {

PathField::PathField(const QString& path, QWidget* parent) : QLineEdit(path, parent) {
  setToolTip(path);
  connect(this, &QLineEdit::textChanged, this, [this](const QString& t) { setToolTip(t); });
}

QString PathField::shown_text() const {
  QStyleOptionFrame option;
  initStyleOption(&option);
  const QRect contents = style()->subElementRect(QStyle::SE_LineEditContents, &option, this);
  // The line edit's own text margins (2 px each side in every Qt style).
  return fontMetrics().elidedText(text(), Qt::ElideMiddle, std::max(contents.width() - 4, 0));
}

void PathField::paintEvent(QPaintEvent* e) {
  if (hasFocus() || shown_text() == text()) {  // editing, or it fits
    QLineEdit::paintEvent(e);
    return;
  }
  QPainter p(this);
  QStyleOptionFrame option;
  initStyleOption(&option);
  style()->drawPrimitive(QStyle::PE_PanelLineEdit, &option, &p, this);
  const QRect contents = style()->subElementRect(QStyle::SE_LineEditContents, &option, this);
  p.setPen(palette().color(isEnabled() ? QPalette::Active : QPalette::Disabled, QPalette::Text));
  p.drawText(contents.adjusted(2, 0, -2, 0), Qt::AlignLeft | Qt::AlignVCenter, shown_text());
}

}  // namespace suiboku::ui
