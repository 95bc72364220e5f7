#pragma once
// A screenshot of the window as drawn, GUI included: asked for by an input script, copied out of
// the swapchain image at the end of the next frame and written as PNG once that frame is done.
#include <string>

#include <vulkan/vulkan.h>

#include "render/Renderer.h"
#include "render/vk/GpuResources.h"
#include "render/vk/RenderTarget.h"

namespace oe::editor {

class Screenshot {
 public:
  explicit Screenshot(const vk::VulkanContext& ctx) : ctx_(ctx) {}
  ~Screenshot() { vk::destroyBuffer(ctx_, buffer_); }
  Screenshot(const Screenshot&) = delete;
  Screenshot& operator=(const Screenshot&) = delete;

  void request(const std::string& path) { path_ = path; }
  bool pending() const { return !path_.empty(); }
  // After the GUI, in the frame's commands: copies the image into a host buffer if one was asked for.
  void record(VkCommandBuffer cmd, const render::TargetImage& image, VkExtent2D extent);
  // After the frame: writes the PNG (and prints where, or why it could not).
  void write(render::Renderer& renderer, VkFormat format);

 private:
  const vk::VulkanContext& ctx_;
  std::string path_;
  vk::Buffer buffer_;
  VkExtent2D extent_{0, 0};
};

}  // namespace oe::editor
