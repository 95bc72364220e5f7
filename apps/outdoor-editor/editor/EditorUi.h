#pragma once
// What the editor's commands ask of the window around them: a question to the user (a file
// dialog, the new-scene dialog) or closing the window. The window implements it; tests record it.

namespace oe::editor {

enum class FileQuestion { Open, SaveAs, ExportGltf, ImportHeightmap, ImportModel };

class EditorUi {
 public:
  virtual ~EditorUi() = default;
  // Asks for a file; the answer runs the matching command again with the path.
  virtual void askForFile(FileQuestion question) = 0;
  virtual void askNewScene() = 0;
  // Closes the window (which asks first when there are unsaved changes).
  virtual void quit() = 0;
};

}  // namespace oe::editor
