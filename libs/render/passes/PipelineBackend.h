#pragma once
// The view through the graphics pipeline: terrain, models and sky into MSAA colour and depth
// images, resolved into the target.
#include <vector>

#include "render/passes/ChunkDraws.h"
#include "render/passes/RasterBackend.h"
#include "render/passes/SceneBindings.h"
#include "render/vk/DeletionQueue.h"
#include "render/vk/GpuResources.h"

namespace oe::render {

class PipelineBackend final : public RasterBackend {
 public:
  PipelineBackend(const vk::VulkanContext& ctx, const SceneBindings& bindings,
                  const RendererOptions& options);
  ~PipelineBackend() override;

  RasterPath path() const override { return RasterPath::Pipeline; }
  void record(const SceneFrame& frame) override;
  void resize(VkExtent2D extent) override;

 private:
  void createPipelines(const RendererOptions& options);
  void beginRendering(VkCommandBuffer cmd, const TargetImage& target, VkExtent2D extent);

  const vk::VulkanContext& ctx_;
  VkPipelineLayout layout_;
  VkFormat format_;
  VkSampleCountFlagBits msaa_;
  vk::DeletionQueue pipelines_;
  // The terrain, and the terrain cross-fading between levels (its fragments dithered: a shader
  // that may discard, kept apart so that the rest keeps early depth tests).
  VkPipeline terrain_ = VK_NULL_HANDLE, terrainFading_ = VK_NULL_HANDLE, sky_ = VK_NULL_HANDLE;
  std::vector<ChunkDraw> whole_, fading_;  // this frame's chunks of each, reused
  ModelPipelines models_{};
  vk::Image msaaColor_, depth_;  // the target's size (no colour image without MSAA)
};

}  // namespace oe::render
