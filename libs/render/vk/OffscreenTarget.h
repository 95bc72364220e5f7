#pragma once
// A headless render target: sRGB colour images (one per frame slot) that can be read back to pixels.
#include "core/image/Png.h"
#include "render/vk/GpuResources.h"
#include "render/vk/RenderTarget.h"

namespace oe::render {

class OffscreenTarget final : public RenderTarget {
 public:
  // Another colour format than RGBA8 sRGB makes a target for drawing only (timing a renderer built
  // for a window's format): readPixels copies the bytes as they are.
  OffscreenTarget(const vk::VulkanContext& ctx, VkExtent2D extent, VkFormat format = VK_FORMAT_R8G8B8A8_SRGB);
  ~OffscreenTarget() override;

  VkExtent2D extent() const override { return images_[0].desc.extent; }
  VkFormat format() const override { return images_[0].desc.format; }
  bool acquire(uint32_t slot, TargetImage& out) override;
  void finish(const TargetImage&) override {}

  // Waits for the GPU, then copies the last rendered frame out as RGBA8 (sRGB, alpha 255), top row first.
  Image8 readPixels();

 private:
  const vk::VulkanContext& ctx_;
  vk::Image images_[2];  // one per frame slot, so two frames in flight never share an image
  int last_ = -1;
};

}  // namespace oe::render
