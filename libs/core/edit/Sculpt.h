#pragma once
// The editor's one entry point for terrain edits: validates a stroke, applies it and records it
// for undo. Bad input changes nothing.
#include "core/edit/BrushStroke.h"
#include "core/edit/UndoStack.h"

namespace oe {

// Returns the box changed (possibly empty: the stroke missed the editable world) or the reason
// the stroke was refused.
Result<Box> sculpt(World& world, UndoStack& undo, const BrushStroke& stroke, std::string label = "sculpt");

}  // namespace oe
