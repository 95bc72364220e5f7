#pragma once
// Procedural, tileable terrain material textures (one layer per built-in material), with a full
// mip chain. RGB is sRGB-encoded albedo; alpha is a height used for blending between materials.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/image/Png.h"
#include "core/voxel/Materials.h"

namespace oe::render {

struct TextureArray {
  int size = 0;  // width = height of mip 0
  int layers = 0;
  int mipLevels = 0;
  // mips[level] holds `layers` images of (size >> level)^2 RGBA8 pixels, layer after layer.
  std::vector<std::vector<uint8_t>> mips;
};

// Deterministic: the same size gives the same bytes. size must be a power of two >= 8.
TextureArray makeTerrainTextures(int size);

// Each layer's mean linear albedo (its 1x1 mip, decoded from sRGB): what a material looks like from
// far away; used for distant shading and exported vertex colours.
std::vector<glm::vec3> meanAlbedo(const TextureArray& t);

// Mip 0 of one layer as an RGBA image (alpha: the blend height, as stored).
Image8 layerImage(const TextureArray& t, int layer);

// Metres (voxels) per texture repeat for each material layer.
float materialTiling(MaterialId m);

}  // namespace oe::render
