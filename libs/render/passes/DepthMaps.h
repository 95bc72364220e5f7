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

  // The part of the terrain the maps cover, seen from eye looking along forward: all of it along
  // an axis it spans at most 2 kMapReach along; otherwise a square of 2 kMapReach centred half
  // that ahead of the eye (where the view is), on a grid of kMapReach / 4, over the terrain's
  // height. The square stays where `previous` had it until its centre would move more than
  // kMapReach / 4, so a flying camera redraws the maps every 192 m, not every frame. Beyond it, a point is
  // lit and open to the sky (a shadow distance, as in every engine).
  struct Region {
    glm::vec3 lo{0.0f}, hi{0.0f};
    glm::vec2 centre{0.0f};  // of the square that follows the camera: where it moved, the maps must follow
    bool follows = false;
  };
  static Region region(const GpuTerrain& terrain, glm::vec3 eye, glm::vec3 forward, const Region& previous);
  // The sun's orthographic view of the region, deep enough for every chunk of the terrain that
  // may shade it.
  static glm::mat4 lightMatrix(const GpuTerrain& terrain, const Region& region, glm::vec3 sunDirection);
  // A top-down orthographic view over the region.
  static glm::mat4 skyMatrix(const Region& region);
  // Half the side of the square the maps cover over a large terrain (voxels): the shadow map's
  // 2048 texels then cover 0.375 voxels each, the sky map's 1024 0.75.
  static constexpr float kMapReach = 384.0f;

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
