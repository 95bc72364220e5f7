#pragma once
// The palettes' pictures in the GUI's texture: the terrain materials' textures always, the model
// types' thumbnails (rendered offscreen) once the model palette is first shown.
#include <vector>

#include "core/image/Png.h"
#include "editor/EditorGui.h"
#include "editor/ImGuiLayer.h"
#include "render/Renderer.h"

namespace oe::editor {

// The terrain materials' textures (opaque), made once; also fills the GUI's colour swatches.
std::vector<Image8> materialPictures(GuiState& state);
// Puts the pictures into the GUI's texture; with `models`, a thumbnail of each of the document's types.
void refreshPaletteImages(GuiState& state, ImGuiLayer& gui, render::Renderer& renderer, Document& doc,
                          const std::vector<Image8>& materials, bool models);

}  // namespace oe::editor
