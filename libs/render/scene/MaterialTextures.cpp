#include "render/scene/MaterialTextures.h"

#include <cstring>
#include <vector>

#include "render/scene/TerrainTextures.h"

namespace oe::render {

MaterialTextures uploadMaterialTextures(const vk::VulkanContext& ctx, int size) {
  MaterialTextures out;
  TextureArray t = makeTerrainTextures(size);
  std::vector<glm::vec3> mean = meanAlbedo(t);
  for (size_t layer = 0; layer < mean.size() && layer < out.averages.size(); ++layer)
    out.averages[layer] = glm::vec4(mean[layer], 1.0f);
  vk::ImageDesc d;
  d.extent = {uint32_t(t.size), uint32_t(t.size)};
  d.format = VK_FORMAT_R8G8B8A8_SRGB;
  d.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  d.mipLevels = uint32_t(t.mipLevels);
  d.layers = uint32_t(t.layers);
  out.image = vk::createImage(ctx, d);
  VkDeviceSize total = 0;
  for (auto& m : t.mips) total += m.size();
  vk::Buffer staging = vk::createBuffer(ctx, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  std::vector<VkBufferImageCopy> regions;
  VkDeviceSize off = 0;
  for (int level = 0; level < t.mipLevels; ++level) {
    std::memcpy(static_cast<uint8_t*>(staging.mapped) + off, t.mips[size_t(level)].data(),
                t.mips[size_t(level)].size());
    VkBufferImageCopy r{};
    r.bufferOffset = off;
    r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, uint32_t(level), 0, uint32_t(t.layers)};
    uint32_t s = uint32_t(t.size >> level);
    r.imageExtent = {s, s, 1};
    regions.push_back(r);
    off += t.mips[size_t(level)].size();
  }
  VkImage image = out.image.image;
  ctx.submitAndWait([&](VkCommandBuffer cmd) {
    vk::transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, d.mipLevels, d.layers);
    vkCmdCopyBufferToImage(cmd, staging.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           uint32_t(regions.size()), regions.data());
    vk::transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, d.mipLevels, d.layers);
  });
  vk::destroyBuffer(ctx, staging);
  return out;
}

}  // namespace oe::render
