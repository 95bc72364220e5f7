#pragma once
// The descriptor layouts every pass shares: set 0 (frame constants, material textures, shadow and
// sky maps) and set 1 (model textures and impostors), both visible to compute shaders too; the
// pipeline layout with ModelPush push constants; the samplers; and each frame slot's set 0.
#include <vulkan/vulkan.h>

#include "render/vk/DeletionQueue.h"
#include "render/vk/VulkanContext.h"

namespace oe::render {

inline constexpr VkShaderStageFlags kPushStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
// Where the terrain pass's one push constant (TerrainPush in terrain.frag: a draw's cross-fade
// window) lies in the range it shares with the models' ModelPush: over ModelPush::draw.
inline constexpr uint32_t kTerrainFadeOffset = 64;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

class SceneBindings {
 public:
  // Everything it creates is registered with `deletion`.
  SceneBindings(const vk::VulkanContext& ctx, vk::DeletionQueue& deletion);

  VkDescriptorSetLayout frameLayout() const { return frameLayout_; }
  VkDescriptorSetLayout modelLayout() const { return modelLayout_; }
  VkPipelineLayout pipelineLayout() const { return pipelineLayout_; }
  VkSampler textureSampler() const { return textureSampler_; }  // trilinear, repeating
  // A frame slot's set 0: its uniform buffer, the material textures, the shadow and sky maps.
  VkDescriptorSet createFrameSet(VkBuffer uniforms, VkImageView textures, VkImageView shadowMap,
                                 VkImageView skyMap);

 private:
  void createSamplers(vk::DeletionQueue& deletion);
  void createLayouts(vk::DeletionQueue& deletion);

  const vk::VulkanContext& ctx_;
  VkSampler textureSampler_ = VK_NULL_HANDLE, shadowSampler_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout frameLayout_ = VK_NULL_HANDLE, modelLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;  // room for the two frame slots' sets
};

}  // namespace oe::render
