// A model type's picture for the editor's palette: rendered offscreen (unlit, as the impostor
// views are) from three quarters above, at twice the size and filtered down.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include "render/scene/GpuModels.h"

namespace oe::render {
namespace {

// Halves an RGBA image with each colour weighted by its alpha (no dark fringes).
Image8 halve(const Image8& in) {
  Image8 out{in.width / 2, in.height / 2, 4, {}};
  out.pixels.resize(size_t(out.width) * size_t(out.height) * 4);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      float c[3] = {0, 0, 0}, a = 0;
      for (int k = 0; k < 4; ++k) {
        const uint8_t* p = &in.pixels[(size_t(2 * y + k / 2) * size_t(in.width) + size_t(2 * x + k % 2)) * 4];
        float w = p[3] / 255.0f;
        for (int i = 0; i < 3; ++i) c[i] += w * p[i];
        a += w;
      }
      uint8_t* o = &out.pixels[(size_t(y) * size_t(out.width) + size_t(x)) * 4];
      for (int i = 0; i < 3; ++i) o[i] = a > 0 ? uint8_t(std::lround(c[i] / a)) : 0;
      o[3] = uint8_t(std::lround(a / 4.0f * 255.0f));
    }
  return out;
}

// A billboard's texture fitted (centred, aspect kept) into a size x size square.
Image8 fitted(const Image8& tex, int size) {
  Image8 out{size, size, 4, std::vector<uint8_t>(size_t(size) * size_t(size) * 4, 0)};
  if (tex.width <= 0 || tex.height <= 0 || tex.channels < 3) return out;
  float s = float(size) / float(std::max(tex.width, tex.height));
  int w = std::max(1, int(float(tex.width) * s)), h = std::max(1, int(float(tex.height) * s));
  int ox = (size - w) / 2, oy = size - h;  // standing on the bottom edge
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int sx = std::min(tex.width - 1, int(float(x) / s)), sy = std::min(tex.height - 1, int(float(y) / s));
      const uint8_t* p = &tex.pixels[(size_t(sy) * size_t(tex.width) + size_t(sx)) * size_t(tex.channels)];
      uint8_t* o = &out.pixels[(size_t(oy + y) * size_t(size) + size_t(ox + x)) * 4];
      o[0] = p[0], o[1] = p[1], o[2] = p[2], o[3] = tex.channels == 4 ? p[3] : 255;
    }
  return out;
}

}  // namespace

Image8 GpuModels::renderThumbnail(ModelLibrary& library, uint32_t type, uint32_t size) {
  size = std::clamp(size, 8u, 512u);
  uploadTypes(library, {type});
  Image8 empty{int(size), int(size), 4, std::vector<uint8_t>(size_t(size) * size * 4, 0)};
  if (type >= types_.size() || !types_[type].uploaded) return empty;
  const GpuModelType& g = types_[type];
  if (g.billboard) {
    const Model* m = library.model(type);
    if (!m || !m->billboard || m->billboard->texture < 0 ||
        size_t(m->billboard->texture) >= m->textures.size())
      return empty;
    return halve(fitted(m->textures[size_t(m->billboard->texture)], int(2 * size)));
  }
  uint32_t px = 2 * size;
  CaptureTarget target = createCaptureTarget(px);
  vk::Buffer readback =
      vk::createBuffer(ctx_, VkDeviceSize(px) * px * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);

  // From the front left, a little above, the bounding sphere filling the view.
  glm::vec3 centre = 0.5f * (g.boundsMin + g.boundsMax);
  float radius = std::max(0.05f, 0.5f * glm::length(g.boundsMax - g.boundsMin));
  const float fov = glm::radians(30.0f);
  float dist = radius / std::sin(0.5f * fov);
  glm::vec3 dir = glm::normalize(glm::vec3(std::sin(0.6f), 0.35f, std::cos(0.6f)));
  glm::mat4 view = glm::lookAtRH(centre + dir * dist, centre, glm::vec3(0, 1, 0));
  glm::mat4 proj = glm::perspectiveRH_ZO(fov, 1.0f, 0.05f * dist, dist + 2.0f * radius);
  proj[1][1] *= -1.0f;  // Vulkan's y points down

  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    drawCapture(cmd, target, type, proj * view, glm::vec4(0.0f));
    VkBufferImageCopy r{};
    r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    r.imageExtent = {px, px, 1};
    vkCmdCopyImageToBuffer(cmd, target.colour.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1,
                           &r);
  });
  Image8 full{int(px), int(px), 4, {}};
  const auto* bytes = static_cast<const uint8_t*>(readback.mapped);
  full.pixels.assign(bytes, bytes + size_t(px) * px * 4);
  destroyCaptureTarget(target);
  vk::destroyBuffer(ctx_, readback);
  return halve(full);
}

}  // namespace oe::render
