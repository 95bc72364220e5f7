#pragma once
// One stamp of the tool in hand at a point of the terrain: a brush stroke (Sculpt, Paint), a model
// placed or scattered (Place; inverted, the selected type erased), or models erased (Erase). Each
// is one undo step of the document.
#include <string>

#include <glm/vec3.hpp>

#include "core/pick/TerrainPick.h"
#include "editor/Document.h"
#include "editor/EditorTools.h"

namespace oe::editor {

// `eye`: where the camera is (a placed model faces away from it). Returns why the edit was
// refused, or "" when it was made.
std::string applyTool(Document& doc, const ToolSettings& tool, const TerrainHit& at, bool invert,
                      glm::vec3 eye);

}  // namespace oe::editor
