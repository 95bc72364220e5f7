#include "editor/Screenshot.h"

#include <cstdio>

#include "core/image/Png.h"

namespace oe::editor {

void Screenshot::record(VkCommandBuffer cmd, const render::TargetImage& ti, VkExtent2D e) {
  if (path_.empty()) return;
  vk::destroyBuffer(ctx_, buffer_);
  buffer_ =
      vk::createBuffer(ctx_, VkDeviceSize(e.width) * e.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  extent_ = e;
  vk::transition(cmd, ti.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  VkBufferImageCopy r{};
  r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  r.imageExtent = {e.width, e.height, 1};
  vkCmdCopyImageToBuffer(cmd, ti.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer_.buffer, 1, &r);
  vk::transition(cmd, ti.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
}

void Screenshot::write(render::Renderer& renderer, VkFormat f) {
  if (path_.empty() || !buffer_.mapped) return;
  renderer.waitIdle();
  Image8 im{int(extent_.width), int(extent_.height), 4, {}};
  const auto* p = static_cast<const uint8_t*>(buffer_.mapped);
  im.pixels.assign(p, p + size_t(im.width) * size_t(im.height) * 4);
  if (f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_B8G8R8A8_UNORM)
    for (size_t i = 0; i < im.pixels.size(); i += 4) std::swap(im.pixels[i], im.pixels[i + 2]);
  for (size_t i = 3; i < im.pixels.size(); i += 4) im.pixels[i] = 255;
  Status s = writePng(path_, im);
  std::printf("%s %s\n", s ? "screenshot" : "screenshot failed:", s ? path_.c_str() : s.error().c_str());
  path_.clear();
}

}  // namespace oe::editor
