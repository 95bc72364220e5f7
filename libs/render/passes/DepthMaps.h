#pragma once
// The depth maps the shading samples: the shadow map (the terrain and models seen from the sun)
// and the sky map (the terrain seen from straight above: where the sky is hidden). Both are drawn
// through the graphics pipeline whichever path draws the view, and only when they change.
#include <span>

#include <glm/mat4x4.hpp>

#include "render/passes/ChunkDraws.h"
#include "render/passes/ModelDraws.h"
#include "render/scene/GpuTerrain.h"
#include "render/vk/DeletionQueue.h"
#include "render/vk/GpuResources.h"

namespace oe::render {

inline constexpr uint32_t kSkyMapSize = 1024;

class DepthMaps {
 public:
  // Both maps start cleared to "no occluder", so frames without shadows can sample them.
  DepthMaps(const vk::VulkanContext& ctx, VkPipelineLayout layout, uint32_t shadowMapSize,
            vk::DeletionQueue& deletion);

  const vk::Image& shadowMap() const { return shadowMap_; }
  const vk::Image& skyMap() const { return skyMap_; }
  // Records the shadow map from lightViewProj: the chunks and the models' shadow draws (their
  // instances in stream). Leaves it in SHADER_READ_ONLY_OPTIMAL.
  void recordShadowMap(VkCommandBuffer cmd, const glm::mat4& lightViewProj, std::span<const ChunkDraw> chunks,
                       const GpuModels& models, VkBuffer stream, std::span<const ModelDraw> draws) const;
  // Records the sky map (the chunks alone) from skyViewProj.
  void recordSkyMap(VkCommandBuffer cmd, const glm::mat4& skyViewProj,
                    std::span<const ChunkDraw> chunks) const;

  // The sun's orthographic view, fitted to the terrain's bounds.
  static glm::mat4 lightMatrix(const GpuTerrain& terrain, glm::vec3 sunDirection);
  // A top-down orthographic view over the terrain.
  static glm::mat4 skyMatrix(const GpuTerrain& terrain);

 private:
  void clearMaps();
  void begin(VkCommandBuffer cmd, const vk::Image& map, const glm::mat4& viewProj) const;
  void end(VkCommandBuffer cmd, const vk::Image& map) const;

  const vk::VulkanContext& ctx_;
  VkPipelineLayout layout_;
  vk::Image shadowMap_, skyMap_;
  VkPipeline terrainDepth_ = VK_NULL_HANDLE;
  ModelPipelines models_{};
};

}  // namespace oe::render
