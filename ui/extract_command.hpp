// ExtractCommand: a new extraction (Extract, Open mesh) as one undo step: it holds
// the painting before and after — project, layers, vectorization — and swaps them exactly, so
// Extract over edits never loses them and the edits before it stay undoable.
#pragma once

#include <QUndoCommand>

#include "ui/document.hpp"

namespace suiboku::ui {

class ExtractCommand : public QUndoCommand {
 public:
  ExtractCommand(Document& doc, Extraction before, Extraction after);
  void redo() override { doc_.apply_extraction(after_); }
  void undo() override { doc_.apply_extraction(before_); }

 private:
  Document& doc_;
  Extraction before_, after_;
};

}  // namespace suiboku::ui
