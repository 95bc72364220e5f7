#include "render/vk/OffscreenTarget.h"

#include <cstring>
#include <stdexcept>

namespace oe::render {

OffscreenTarget::OffscreenTarget(const vk::VulkanContext& ctx, VkExtent2D extent, VkFormat format)
    : ctx_(ctx) {
  vk::ImageDesc d;
  d.extent = extent;
  d.format = format;
  // Transfer destination: the compute rasteriser copies its frame in.
  d.usage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  for (vk::Image& im : images_) im = vk::createImage(ctx, d);
}

OffscreenTarget::~OffscreenTarget() {
  vkDeviceWaitIdle(ctx_.device());
  for (vk::Image& im : images_) vk::destroyImage(ctx_, im);
}

bool OffscreenTarget::acquire(uint32_t slot, TargetImage& out) {
  out = {};
  out.image = images_[slot & 1].image;
  out.view = images_[slot & 1].view;
  out.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  last_ = int(slot & 1);
  return true;
}

Image8 OffscreenTarget::readPixels() {
  if (last_ < 0) throw std::logic_error("OffscreenTarget::readPixels before any frame");
  VkExtent2D e = extent();
  VkDeviceSize bytes = VkDeviceSize(e.width) * e.height * 4;
  vk::Buffer buf = vk::createBuffer(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {e.width, e.height, 1};
    vkCmdCopyImageToBuffer(cmd, images_[last_].image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buf.buffer, 1,
                           &region);
  });
  Image8 im{int(e.width), int(e.height), 4, std::vector<uint8_t>(size_t(bytes))};
  std::memcpy(im.pixels.data(), buf.mapped, size_t(bytes));
  // The picture is opaque; the alpha the passes leave (alpha-to-coverage writes its coverage
  // alpha) is not part of it, and viewers would show it as see-through edges.
  for (size_t i = 3; i < im.pixels.size(); i += 4) im.pixels[i] = 255;
  vk::destroyBuffer(ctx_, buf);
  return im;
}

}  // namespace oe::render
