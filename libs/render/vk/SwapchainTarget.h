#pragma once
// A window's swapchain as a render target. The surface comes from the windowing layer (GLFW in the
// app), so this library needs no window system headers. Recreate it when acquire() returns false.
#include <vector>

#include "render/vk/RenderTarget.h"
#include "render/vk/VulkanContext.h"

namespace oe::render {

class SwapchainTarget final : public RenderTarget {
 public:
  // extent: the window's framebuffer size in pixels (used when the surface does not fix it).
  SwapchainTarget(const vk::VulkanContext& ctx, VkSurfaceKHR surface, VkExtent2D extent, bool vsync);
  ~SwapchainTarget() override;

  VkExtent2D extent() const override { return extent_; }
  VkFormat format() const override { return format_; }
  bool acceptsCopies() const override { return acceptsCopies_; }
  bool acquire(uint32_t slot, TargetImage& out) override;
  void finish(const TargetImage& image) override;

  // Rebuilds the swapchain for a new framebuffer size (after a resize or an out-of-date result).
  void recreate(VkExtent2D extent);
  // The colour format the swapchain will use on this surface (for creating the renderer first).
  static VkFormat chooseFormat(const vk::VulkanContext& ctx, VkSurfaceKHR surface);

 private:
  void create(VkExtent2D extent);
  void destroy();

  const vk::VulkanContext& ctx_;
  VkSurfaceKHR surface_;
  bool vsync_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkSemaphore> rendered_;  // one per swapchain image
  VkSemaphore acquired_[2] = {};       // one per frame slot
  uint32_t current_ = 0;
  bool outOfDate_ = false;
  bool acceptsCopies_ = false;
};

}  // namespace oe::render
