#include "editor/BrushDrag.h"

#include <glm/geometric.hpp>

#include "editor/ApplyTool.h"
#include "editor/Editor.h"

namespace oe::editor {

void BrushDrag::press(bool invert) {
  if (editor_.refuseWhileBusy()) return;
  active_ = true;
  lastStamp_.reset();
  start_ = editor_.doc().undoStack().mark();
  editor_.doc().beginStroke();
  stamp(invert);
}

void BrushDrag::move(bool invert) {
  const ToolSettings& t = editor_.tool;
  bool stamps = t.mode != Mode::Place || t.scatter || invert;
  const auto& hover = editor_.hover;
  if (active_ && stamps && hover && lastStamp_ &&
      glm::length(hover->position - *lastStamp_) >= t.spacingFraction * t.radius)
    stamp(invert);
}

void BrushDrag::release() {
  if (!active_) return;
  active_ = false;
  editor_.doc().endStroke();  // the whole drag is one undo step
  if (editor_.doc().undoStack().mark() != start_) editor_.history().logNewest();
}

void BrushDrag::cut() {
  if (active_) editor_.doc().endStroke();
  active_ = false;
}

void BrushDrag::stamp(bool invert) {
  if (!editor_.hover || editor_.refuseWhileBusy()) return;
  if (editor_.hover->level > 0) {  // drawn coarse: the tool acts on the full-detail surface
    editor_.hover = editor_.doc().refine(*editor_.hover, editor_.camera().camera().position);
    if (!editor_.hover) return;
  }
  std::string err =
      applyTool(editor_.doc(), editor_.tool, *editor_.hover, invert, editor_.camera().camera().position);
  if (!err.empty()) editor_.status = err;
  editor_.markEdited();
  lastStamp_ = editor_.hover->position;
  editor_.syncScene();
}

}  // namespace oe::editor
