#include "ui/stroke_edit_command.hpp"

#include "ui/document.hpp"

namespace suiboku::ui {

StrokeEditCommand::StrokeEditCommand(Document& doc, StrokeEdit edit, int drag)
    : doc_(doc), edit_(std::move(edit)), drag_(drag) {
  setText(QString::fromStdString(edit_.name));
}

void StrokeEditCommand::redo() {
  doc_.apply_edit(edit_, true);
}

void StrokeEditCommand::undo() {
  doc_.apply_edit(edit_, false);
}

bool StrokeEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const StrokeEditCommand*>(other);
  if (!o || o->drag_ != drag_ || o->edit_.name != edit_.name || !edits_chain(edit_, o->edit_))
    return false;
  edit_ = chain_edits(edit_, o->edit_);
  return true;
}

SplitCommand::SplitCommand(Document& doc, float mu_before, std::vector<Polyline2D> before,
                           float mu_after, std::vector<Polyline2D> after, StrokeEdit edit, int drag)
    : doc_(doc),
      mu_before_(mu_before),
      mu_after_(mu_after),
      before_(std::move(before)),
      after_(std::move(after)),
      edit_(std::move(edit)),
      drag_(drag) {
  setText(QString("Split (μ %1)").arg(static_cast<double>(mu_after_)));
}

void SplitCommand::redo() {
  doc_.apply_split(mu_after_, after_, edit_, true);
}

void SplitCommand::undo() {
  doc_.apply_split(mu_before_, before_, edit_, false);
}

bool SplitCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const SplitCommand*>(other);
  if (!o || o->drag_ != drag_ || !edits_chain(edit_, o->edit_)) return false;
  edit_ = chain_edits(edit_, o->edit_);
  mu_after_ = o->mu_after_;
  after_ = o->after_;
  setText(QString("Split (μ %1)").arg(static_cast<double>(mu_after_)));
  return true;
}

DetailCommand::DetailCommand(Document& doc, DetailState before, DetailState after, int drag)
    : doc_(doc), before_(std::move(before)), after_(std::move(after)), drag_(drag) {
  name();
}

void DetailCommand::name() {
  setText(QString("Detail %1").arg(static_cast<double>(after_.detail)));
}

void DetailCommand::redo() {
  doc_.apply_detail(after_);
}

void DetailCommand::undo() {
  doc_.apply_detail(before_);
}

bool DetailCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const DetailCommand*>(other);
  if (!o || o->drag_ != drag_) return false;
  after_ = o->after_;
  name();
  return true;
}

}  // namespace suiboku::ui
