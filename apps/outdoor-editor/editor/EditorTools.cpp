#include "editor/EditorTools.h"

#include "core/voxel/Materials.h"

namespace oe::editor {
namespace {

int wrap(int value, int count) {
  return count > 0 ? ((value % count) + count) % count : 0;
}

}  // namespace

void cycleChoice(ToolSettings& t, int step, uint32_t modelTypes) {
  if (t.mode == Mode::Place)
    t.modelType = uint32_t(wrap(int(t.modelType) + step, int(modelTypes)));
  else if (t.mode == Mode::Paint)
    t.material = MaterialId(wrap(int(t.material) + step, kMaterialCount));
  else
    t.brush = wrap(t.brush + step, int(brushPresets().size()));
}

}  // namespace oe::editor
