#include "editor/History.h"

#include "editor/Editor.h"

namespace oe::editor {

void History::undo() {
  if (editor_.refuseWhileBusy()) return;
  editor_.markEdited();
  if (editor_.doc().undo()) editor_.status = "undone", log("undone ", 0);
  editor_.syncScene();
}

void History::redo() {
  if (editor_.refuseWhileBusy()) return;
  editor_.markEdited();
  if (editor_.doc().redo()) editor_.status = "redone", log("redone ", -1);
  editor_.syncScene();
}

void History::log(const std::string& what, int offset) {
  const UndoStack& u = editor_.doc().undoStack();
  size_t at = u.undoCount() + size_t(offset + 1);
  if (at == 0 || at > u.size()) return;
  editor_.log("history: " + what + u.label(at - 1));
}

}  // namespace oe::editor
