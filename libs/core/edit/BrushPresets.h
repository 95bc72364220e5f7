#pragma once
// The named brushes, as data: one row each, read by the command line's scripts, the editor's
// brush list and its tools. Adding a brush is adding a row (plus, for a new shape or falloff, its
// file in shapes/ or falloffs/ and a line in BrushShapes.cpp).
#include <span>
#include <string_view>

#include "core/edit/BrushStroke.h"

namespace oe {

struct BrushPreset {
  const char* name;
  BrushShape shape;
  Falloff falloff;
  Operation operation;
  float fixedRadius;            // > 0: the brush always has this radius (the drill); 0: the user's
  bool sculptChoosesOperation;  // the sculpt tool's add/subtract applies (the volume brushes)
};

std::span<const BrushPreset> brushPresets();
// The row named `name`, or null.
const BrushPreset* findBrushPreset(std::string_view name);
// A stroke of the preset with the default radius (or its fixed one) and strength.
BrushStroke presetStroke(const BrushPreset& preset);

}  // namespace oe
