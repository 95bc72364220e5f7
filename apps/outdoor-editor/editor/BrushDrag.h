#pragma once
// A press, drag and release of the left button with the tool in hand. The press stamps once;
// moving stamps again each time the point under the cursor has moved spacingFraction x radius
// from the last stamp (a single placement needs a click each, unless scattering or erasing); the
// release folds every stamp into one undo step and logs it.
#include <cstdint>
#include <optional>

#include <glm/vec3.hpp>

namespace oe::editor {

class Editor;

class BrushDrag {
 public:
  explicit BrushDrag(Editor& editor) : editor_(editor) {}
  // At the editor's hover point (picked by the caller); invert is Shift.
  void press(bool invert);
  // The cursor moved and the hover point was picked again.
  void move(bool invert);
  void release();
  // Ends the drag without a release (a task starts): still one undo step.
  void cut();
  bool active() const { return active_; }

 private:
  void stamp(bool invert);
  Editor& editor_;
  bool active_ = false;
  std::optional<glm::vec3> lastStamp_;
  uint64_t start_ = 0;  // the history's mark at the press
};

}  // namespace oe::editor
