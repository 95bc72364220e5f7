#pragma once
// A terrain-only edit: validates a stroke, applies it and records it for undo (bad input changes
// nothing). Tests and benchmarks use it; the editor and `apply` go through sculptScene
// (scene/Resnap.h), which also moves the models standing on the changed ground.
#include "core/edit/BrushStroke.h"
#include "core/edit/UndoStack.h"

namespace oe {

// Returns the box changed (possibly empty: the stroke missed the editable world) or the reason
// the stroke was refused.
Result<Box> sculpt(World& world, UndoStack& undo, const BrushStroke& stroke, std::string label = "sculpt");

}  // namespace oe
