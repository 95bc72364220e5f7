#pragma once
// Dear ImGui (Debian's 1.86, whose Vulkan backend needs a VkRenderPass) drawn over a frame: a
// render pass that loads the rendered scene and keeps the image in COLOR_ATTACHMENT_OPTIMAL,
// with one framebuffer per target image view.
#include <unordered_map>
#include <vector>

#include <imgui.h>

#include <vulkan/vulkan.h>

#include "core/image/Png.h"
#include "render/vk/VulkanContext.h"

struct GLFWwindow;

namespace oe::editor {

// Where an image put into the atlas lies: ImGui::Image(ImGui::GetIO().Fonts->TexID, size, uv0, uv1).
struct AtlasImage {
  ImVec2 uv0, uv1;
};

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
  // Puts RGBA images (sRGB) into the GUI's texture, replacing those put before; call between
  // frames. Returns where each lies.
  std::vector<AtlasImage> setImages(const std::vector<Image8>& images);

 private:
  void initBackend();
  void uploadAtlas();
  const vk::VulkanContext& ctx_;
  uint32_t imageCount_;
  VkRenderPass renderPass_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::unordered_map<VkImageView, std::pair<VkFramebuffer, VkExtent2D>> framebuffers_;
};

}  // namespace oe::editor
