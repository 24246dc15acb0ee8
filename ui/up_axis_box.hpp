// The model's up axis in the Model dock (issue "strokes a painter would draw", item 5): Auto (the
// documented guess, core/view/up_axis.hpp, made when Extract runs; the guessed axis shown beside
// it) or one of ±x, ±y, ±z, as `suiboku-cli paint --up` takes them.
#pragma once

#include <QComboBox>
#include <optional>

#include "core/view/up_axis.hpp"

namespace suiboku::ui {

class UpAxisBox : public QComboBox {
  Q_OBJECT

 public:
  explicit UpAxisBox(QWidget* parent = nullptr);
  // nullopt: Auto.
  std::optional<UpAxis> choice() const;
  // Shows `up` as the choice (a reopened project's axis), without emitting chosen().
  void show_axis(UpAxis up);
  // Auto stays the choice; its text names what the guess found.
  void show_guess(UpAxis up);

 signals:
  void chosen(std::optional<UpAxis> up);  // by the user
};

}  // namespace suiboku::ui
