#pragma once
// Dear ImGui (Debian's 1.86, whose Vulkan backend needs a VkRenderPass) drawn over a frame: a
// render pass that loads the rendered scene and keeps the image in COLOR_ATTACHMENT_OPTIMAL,
// with one framebuffer per target image view.
#include <unordered_map>

#include <vulkan/vulkan.h>

#include "render/VulkanContext.h"

struct GLFWwindow;

namespace oe::editor {

class ImGuiLayer {
 public:
  ImGuiLayer(const vk::VulkanContext& ctx, GLFWwindow* window, VkFormat format, uint32_t imageCount);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void newFrame();  // before building the GUI
  // Records the GUI built since newFrame() into cmd, over `view` (extent pixels).
  void record(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent);
  // Framebuffers refer to image views: drop them when the swapchain is recreated.
  void forgetFramebuffers();

 private:
  const vk::VulkanContext& ctx_;
  VkRenderPass renderPass_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::unordered_map<VkImageView, std::pair<VkFramebuffer, VkExtent2D>> framebuffers_;
};

}  // namespace oe::editor
