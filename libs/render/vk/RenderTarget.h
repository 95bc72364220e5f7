#pragma once
// Where a frame goes: an offscreen image (headless, read back to PNG) or a window's swapchain.
#include <vulkan/vulkan.h>

namespace oe::render {

struct TargetImage {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkSemaphore waitBeforeWriting = VK_NULL_HANDLE;  // signalled when the image may be written
  VkSemaphore signalWhenDone = VK_NULL_HANDLE;     // the renderer signals it when the frame is done
  VkImageLayout finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
};

class RenderTarget {
 public:
  virtual ~RenderTarget() = default;
  virtual VkExtent2D extent() const = 0;
  virtual VkFormat format() const = 0;
  // Whether its images can be copied into (transfer destination): an unchanged frame is copied
  // from the last one (Renderer::render).
  virtual bool acceptsCopies() const { return true; }
  // Gets the image for frame slot `slot` (0 or 1). False when the target is out of date and must
  // be recreated (a resized window); nothing is drawn then.
  virtual bool acquire(uint32_t slot, TargetImage& out) = 0;
  // Called after the frame was submitted (presents a swapchain image).
  virtual void finish(const TargetImage& image) = 0;
};

}  // namespace oe::render
