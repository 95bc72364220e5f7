#include "editor/ToolStroke.h"

namespace oe::editor {
namespace {

Operation operationOf(const ToolSettings& t, const BrushPreset& brush, Operation preset, bool invert) {
  Operation op = preset;
  if (t.mode == Mode::Paint)
    op = Operation::Paint;
  else if (brush.sculptChoosesOperation)
    op = t.sculptOperation;
  if (invert && op == Operation::Add) return Operation::Subtract;
  if (invert && op == Operation::Subtract) return Operation::Add;
  return op;
}

}  // namespace

BrushStroke toolStroke(const ToolSettings& t, const TerrainHit& at, bool invert) {
  const BrushPreset& brush = toolBrush(t);
  BrushStroke s = presetStroke(brush);
  s.centre = at.position;
  s.radius = toolRadius(t);
  s.strength = t.strength;
  s.falloff = t.falloff;
  s.material = t.material;
  s.operation = operationOf(t, brush, s.operation, invert);
  if (s.operation == Operation::Flatten) s.planeNormal = at.normal;
  return s;
}

}  // namespace oe::editor
