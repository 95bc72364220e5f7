#pragma once
// The view through the graphics pipeline: terrain, models and sky into MSAA colour and depth
// images, resolved into the target.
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
  VkPipeline terrain_ = VK_NULL_HANDLE, sky_ = VK_NULL_HANDLE;
  ModelPipelines models_{};
  vk::Image msaaColor_, depth_;  // the target's size (no colour image without MSAA)
};

}  // namespace oe::render
