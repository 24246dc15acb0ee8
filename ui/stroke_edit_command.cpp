#include "ui/stroke_edit_command.hpp"

#include <QCoreApplication>
#include <iterator>

#include "ui/document.hpp"

namespace suiboku::ui {
namespace {

// The undo history's text for each EditKind, in its order (core/strokes/stroke_edits.hpp).
constexpr const char* kEditNames[] = {QT_TRANSLATE_NOOP("StrokeEditCommand", "Split"),
                                      QT_TRANSLATE_NOOP("StrokeEditCommand", "Pick"),
                                      QT_TRANSLATE_NOOP("StrokeEditCommand", "Unpick"),
                                      QT_TRANSLATE_NOOP("StrokeEditCommand", "Delete"),
                                      QT_TRANSLATE_NOOP("StrokeEditCommand", "Merge"),
                                      QT_TRANSLATE_NOOP("StrokeEditCommand", "Insert"),
                                      QT_TRANSLATE_NOOP("StrokeEditCommand", "Extend"),
                                      QT_TRANSLATE_NOOP("StrokeEditCommand", "Thickness"),
                                      QT_TRANSLATE_NOOP("StrokeEditCommand", "Style"),
                                      QT_TRANSLATE_NOOP("StrokeEditCommand", "Width")};
static_assert(std::size(kEditNames) == enum_names(EditKind{}).size());

QString split_text(float mu) {
  return QCoreApplication::translate("SplitCommand", "Split (μ %1)").arg(static_cast<double>(mu));
}

}  // namespace

QString edit_text(EditKind kind) {
  return QCoreApplication::translate("StrokeEditCommand",
                                     kEditNames[static_cast<std::size_t>(kind)]);
}

StrokeEditCommand::StrokeEditCommand(Document& doc, StrokeEdit edit, int drag)
    : doc_(doc), edit_(std::move(edit)), drag_(drag) {
  setText(edit_text(edit_.kind));
}

void StrokeEditCommand::redo() {
  doc_.apply_edit(edit_, true);
}

void StrokeEditCommand::undo() {
  doc_.apply_edit(edit_, false);
}

bool StrokeEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const StrokeEditCommand*>(other);
  if (!o || o->drag_ != drag_ || o->edit_.kind != edit_.kind || !edits_chain(edit_, o->edit_))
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
  setText(split_text(mu_after_));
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
  setText(split_text(mu_after_));
  return true;
}

DetailCommand::DetailCommand(Document& doc, DetailState before, DetailState after, int drag)
    : doc_(doc), before_(std::move(before)), after_(std::move(after)), drag_(drag) {
  update_text();
}

void DetailCommand::update_text() {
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
  update_text();
  return true;
}

}  // namespace suiboku::ui
