#pragma once
// A headless render target: an sRGB colour image that can be read back to pixels.
#include "core/io/Png.h"
#include "render/GpuResources.h"
#include "render/RenderTarget.h"

namespace oe::render {

class OffscreenTarget final : public RenderTarget {
 public:
  OffscreenTarget(const vk::VulkanContext& ctx, VkExtent2D extent);
  ~OffscreenTarget() override;

  VkExtent2D extent() const override { return image_.desc.extent; }
  VkFormat format() const override { return image_.desc.format; }
  bool acquire(uint32_t slot, TargetImage& out) override;
  void finish(const TargetImage&) override {}

  // Waits for the GPU, then copies the last rendered frame out as RGBA8 (sRGB), top row first.
  Image8 readPixels();

 private:
  const vk::VulkanContext& ctx_;
  vk::Image image_;
  bool rendered_ = false;
};

}  // namespace oe::render
