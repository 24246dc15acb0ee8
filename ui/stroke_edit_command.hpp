// One QUndoCommand per kind of edit (Qt's undo-framework example):
//   StrokeEditCommand  a core StrokeEdit (pick, delete, merge, insert, extend, width, style) —
//                      exact to apply and revert (core/strokes/stroke_edits.hpp);
//   SplitCommand       a new splitting ratio μ: the polylines and the vectorized strokes;
//   DetailCommand      a new detail: the automatic selection's picks (core/pipeline/reselect.hpp).
// Consecutive commands of one slider drag merge into one step: the merged edit removes what the
// first removed and inserts what the last inserted, which is exact because each step's removals
// are the previous step's insertions (checked; otherwise they do not merge).
#pragma once

#include <QString>
#include <QUndoCommand>
#include <cstdint>
#include <vector>

#include "core/strokes/stroke_edits.hpp"

namespace suiboku::ui {

class Document;

// An edit's name in the undo history, translated.
QString edit_text(EditKind kind);

class StrokeEditCommand : public QUndoCommand {
 public:
  StrokeEditCommand(Document& doc, StrokeEdit edit, int drag);
  void redo() override;
  void undo() override;
  int id() const override { return drag_ ? 1 : -1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document& doc_;
  StrokeEdit edit_;
  int drag_;
};

class SplitCommand : public QUndoCommand {
 public:
  SplitCommand(Document& doc, float mu_before, std::vector<Polyline2D> before, float mu_after,
               std::vector<Polyline2D> after, StrokeEdit edit, int drag);
  void redo() override;
  void undo() override;
  int id() const override { return drag_ ? 2 : -1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document& doc_;
  float mu_before_, mu_after_;
  std::vector<Polyline2D> before_, after_;
  StrokeEdit edit_;
  int drag_;
};

// What a detail step changes: the project's detail and default pick, and which strokes are picked.
struct DetailState {
  float detail = 0.0f;
  DefaultPick pick = DefaultPick::Auto;
  std::vector<std::uint64_t> picked;  // ids
};

// Exact by construction: each side is the whole picked set, so a drag's steps merge into one
// whatever they changed.
class DetailCommand : public QUndoCommand {
 public:
  DetailCommand(Document& doc, DetailState before, DetailState after, int drag);
  void redo() override;
  void undo() override;
  int id() const override { return drag_ ? 3 : -1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  void update_text();
  Document& doc_;
  DetailState before_, after_;
  int drag_;
};

}  // namespace suiboku::ui
