#pragma once
// The terrain under the mouse cursor. Cursor positions come in window points; the image is drawn
// in framebuffer pixels, which differ on HiDPI screens by `scale`.
#include <optional>

#include <glm/vec2.hpp>

#include "core/pick/TerrainPick.h"
#include "editor/Document.h"

namespace oe::editor {

struct Viewport {
  int width = 0, height = 0;    // framebuffer pixels
  glm::vec2 scale{1.0f, 1.0f};  // framebuffer pixels per window point
};

// Nothing when the viewport is empty (a minimised window) or the ray misses the terrain.
std::optional<TerrainHit> pickUnderCursor(Document& doc, Camera camera, const Viewport& viewport,
                                          glm::vec2 cursorPoints);

}  // namespace oe::editor
