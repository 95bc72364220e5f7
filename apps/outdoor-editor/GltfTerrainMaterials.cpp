#include "GltfTerrainMaterials.h"

#include "core/voxel/Materials.h"
#include "render/scene/TerrainTextures.h"

namespace oe {

void addTerrainMaterials(GltfOptions& opt) {
  // Vertex colours: each material's mean albedo (the last mip of its generated texture).
  render::TextureArray tex = render::makeTerrainTextures(128);
  opt.materialColours = render::meanAlbedo(tex);
  // Textured terrain: one glTF material per terrain material with its generated texture.
  for (int layer = 0; layer < tex.layers && layer < kMaterialCount; ++layer) {
    opt.materialTextures.push_back(render::layerImage(tex, layer));
    opt.materialTiling.push_back(render::materialTiling(MaterialId(layer)));
  }
}

}  // namespace oe
