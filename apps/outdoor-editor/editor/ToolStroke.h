#pragma once
// The brush stroke the Sculpt or Paint tool makes at a point of the terrain: the brush preset with
// the tool's radius, strength, falloff and material. Paint always paints; Shift (invert) swaps Add
// and Subtract; Flatten flattens towards the plane of the surface hit.
#include "core/edit/BrushStroke.h"
#include "core/pick/TerrainPick.h"
#include "editor/EditorTools.h"

namespace oe::editor {

BrushStroke toolStroke(const ToolSettings& tool, const TerrainHit& at, bool invert);

}  // namespace oe::editor
