#include "core/edit/Sculpt.h"

namespace oe {

Result<Box> sculpt(World& world, UndoStack& undo, const BrushStroke& stroke, std::string label) {
  if (Status s = validateStroke(stroke); !s) return Error{s.error()};
  Box box = editableBox(world, strokeBounds(stroke));
  if (box.empty()) return box;
  thread_local std::vector<Voxel> before;
  before.resize(size_t(box.volume()));
  world.readVoxels(box, before.data());
  Box written = applyStroke(world, stroke);
  undo.record(std::move(label), written, before, world);
  return written;
}

}  // namespace oe
