#include "render/GpuTerrain.h"

#include <algorithm>
#include <cstring>

#include <glm/common.hpp>

namespace oe::render {

GpuTerrain::~GpuTerrain() {
  clear();
  vk::destroyBuffer(ctx_, staging_);
}

void GpuTerrain::clear() {
  for (auto& [c, g] : chunks_) vk::destroyBuffer(ctx_, g.buffer);
  chunks_.clear();
}

void GpuTerrain::update(const World& world, const TerrainMesh& mesh, std::span<const ChunkCoord> coords) {
  struct Pending {
    const ChunkMesh* mesh;
    GpuChunk* gpu;
    VkDeviceSize stagingOffset, vertexBytes, indexBytes;
  };
  std::vector<Pending> pending;
  VkDeviceSize total = 0;
  for (ChunkCoord c : coords) {
    auto it = chunks_.find(c);
    if (it != chunks_.end()) {
      vk::destroyBuffer(ctx_, it->second.buffer);
      chunks_.erase(it);
    }
    if (!world.containsChunk(c)) continue;
    const ChunkMesh& m = mesh.mesh(world, c);
    if (m.empty()) continue;
    GpuChunk& g = chunks_[c];
    VkDeviceSize vb = m.vertices.size() * sizeof(MeshVertex), ib = m.indices.size() * sizeof(uint32_t);
    g.buffer = vk::createBuffer(ctx_, vb + ib, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
    g.indexOffset = vb;
    g.indexCount = uint32_t(m.indices.size());
    g.lo = g.hi = m.vertices[0].position;
    for (const MeshVertex& v : m.vertices) g.lo = glm::min(g.lo, v.position), g.hi = glm::max(g.hi, v.position);
    pending.push_back({&m, &g, total, vb, ib});
    total += vb + ib;
  }
  if (pending.empty()) return;
  if (staging_.size < total) {
    vk::destroyBuffer(ctx_, staging_);
    staging_ = vk::createBuffer(ctx_, std::max<VkDeviceSize>(total, VkDeviceSize(1) << 20), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  }
  auto* dst = static_cast<uint8_t*>(staging_.mapped);
  for (const Pending& p : pending) {
    std::memcpy(dst + p.stagingOffset, p.mesh->vertices.data(), size_t(p.vertexBytes));
    std::memcpy(dst + p.stagingOffset + p.vertexBytes, p.mesh->indices.data(), size_t(p.indexBytes));
  }
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    for (const Pending& p : pending) {
      VkBufferCopy region{p.stagingOffset, 0, p.vertexBytes + p.indexBytes};
      vkCmdCopyBuffer(cmd, staging_.buffer, p.gpu->buffer.buffer, 1, &region);
    }
  });
  uploadedBytes_ += size_t(total);
}

void GpuTerrain::bounds(glm::vec3* lo, glm::vec3* hi) const {
  *lo = glm::vec3(1e30f);
  *hi = glm::vec3(-1e30f);
  for (auto& [c, g] : chunks_) *lo = glm::min(*lo, g.lo), *hi = glm::max(*hi, g.hi);
  if (chunks_.empty()) *lo = *hi = glm::vec3(0.0f);
}

}  // namespace oe::render
