#pragma once
// Undo and redo from the editor, and one log line per History entry made, undone or redone
// ("history: sculpt (4 stamps)", "history: undone sculpt") for the terminal and the window tests.
#include <string>

namespace oe::editor {

class Editor;

class History {
 public:
  explicit History(Editor& editor) : editor_(editor) {}
  void undo();
  void redo();
  // Logs the newest step (just recorded), prefixed by `what`.
  void logNewest(const std::string& what = "") { log(what, -1); }

 private:
  // offset -1: the newest step done; 0: the one just undone.
  void log(const std::string& what, int offset);
  Editor& editor_;
};

}  // namespace oe::editor
