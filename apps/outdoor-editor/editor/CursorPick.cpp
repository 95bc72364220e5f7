#include "editor/CursorPick.h"

namespace oe::editor {

std::optional<TerrainHit> pickUnderCursor(Document& doc, Camera cam, const Viewport& v, glm::vec2 cursor) {
  if (v.width <= 0 || v.height <= 0) return std::nullopt;
  cam.aspect = float(v.width) / float(v.height);
  Ray ray = cam.rayThroughPixel(cursor.x * v.scale.x, cursor.y * v.scale.y, v.width, v.height);
  return doc.pickAsDrawn(ray);  // the triangles drawn; reads only, so a running task is safe
}

}  // namespace oe::editor
