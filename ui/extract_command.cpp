#include "ui/extract_command.hpp"

#include <QCoreApplication>

namespace suiboku::ui {

ExtractCommand::ExtractCommand(Document& doc, Extraction before, Extraction after)
    : QUndoCommand(QCoreApplication::translate("ExtractCommand", "Extract")),
      doc_(doc),
      before_(std::move(before)),
      after_(std::move(after)) {}

}  // namespace suiboku::ui
