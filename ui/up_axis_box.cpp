#include "ui/up_axis_box.hpp"

#include <QSignalBlocker>

namespace suiboku::ui {
namespace {

constexpr UpAxis kAxes[] = {UpAxis::PosY, UpAxis::PosZ, UpAxis::PosX,
                            UpAxis::NegY, UpAxis::NegZ, UpAxis::NegX};

QString axis_text(UpAxis up) {
  const std::string_view name = up_axis_name(up);
  const QString n = QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
  return n.startsWith('-') ? "−" + n.mid(1) : "+" + n;
}

}  // namespace

UpAxisBox::UpAxisBox(QWidget* parent) : QComboBox(parent) {
  setObjectName("up_axis");
  setToolTip(
      tr("Which axis of the model points up in the painting; Auto guesses from how the "
         "model would stand"));
  addItem(tr("Auto"));
  for (const UpAxis up : kAxes) addItem(axis_text(up), static_cast<int>(up));
  connect(this, &QComboBox::activated, this, [this] { emit chosen(choice()); });
}

std::optional<UpAxis> UpAxisBox::choice() const {
  if (currentIndex() <= 0) return std::nullopt;
  return static_cast<UpAxis>(currentData().toInt());
}

void UpAxisBox::show_axis(UpAxis up) {
  const QSignalBlocker quiet(this);
  setCurrentIndex(findData(static_cast<int>(up)));
}

void UpAxisBox::show_guess(UpAxis up) {
  setItemText(0, tr("Auto (%1)").arg(axis_text(up)));
}

}  // namespace suiboku::ui
