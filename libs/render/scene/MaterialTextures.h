#pragma once
// The terrain's material texture array on the GPU (TerrainTextures.h makes it), with each layer's
// mean albedo: what a material looks like from far away.
#include <array>

#include <glm/vec4.hpp>

#include "render/passes/FrameUniforms.h"
#include "render/vk/GpuResources.h"

namespace oe::render {

struct MaterialTextures {
  vk::Image image;  // sRGB array, every mip level, in SHADER_READ_ONLY_OPTIMAL
  std::array<glm::vec4, kMaterialLayers> averages{};
};

// Synthesises the textures at size x size texels and uploads them (waits for the upload).
MaterialTextures uploadMaterialTextures(const vk::VulkanContext& ctx, int size);

}  // namespace oe::render
