#include "editor/PaletteImages.h"

#include "core/voxel/Materials.h"
#include "render/scene/TerrainTextures.h"

namespace oe::editor {

std::vector<Image8> materialPictures(GuiState& state) {
  render::TextureArray tex = render::makeTerrainTextures(64);
  state.swatches = render::meanAlbedo(tex);
  std::vector<Image8> out;
  for (int m = 0; m < tex.layers && m < kMaterialCount; ++m) {
    Image8 im = render::layerImage(tex, m);
    for (size_t i = 3; i < im.pixels.size(); i += 4) im.pixels[i] = 255;  // alpha holds blend heights
    out.push_back(std::move(im));
  }
  return out;
}

void refreshPaletteImages(GuiState& state, ImGuiLayer& gui, render::Renderer& renderer, Document& doc,
                          const std::vector<Image8>& materials, bool models) {
  std::vector<Image8> images = materials;
  if (models)
    for (uint32_t t = 0; t < doc.catalog().size(); ++t)
      images.push_back(renderer.modelThumbnail(doc.library(), t, 64));
  std::vector<AtlasImage> where = gui.setImages(images);
  state.materialImages.assign(where.begin(), where.begin() + long(materials.size()));
  state.modelImages.assign(where.begin() + long(materials.size()), where.end());
  state.modelImagesOf = models ? &doc : nullptr;
  state.wantModelImages = false;
}

}  // namespace oe::editor
