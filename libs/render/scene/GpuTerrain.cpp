#include "render/scene/GpuTerrain.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tbb/parallel_for.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace oe::render {

GpuTerrain::~GpuTerrain() {
  clear();
  vk::destroyBuffer(ctx_, staging_);
}

void GpuTerrain::clear() {
  for (auto& [c, g] : chunks_) vk::destroyBuffer(ctx_, g.buffer);
  chunks_.clear();
}

void GpuTerrain::update(const World& world, const TerrainMesh& mesh, std::span<const ChunkCoord> coords,
                        const glm::vec3* eye, float lodDistance) {
  struct Pending {
    const ChunkMesh* mesh;
    GpuChunk* gpu;
    VkDeviceSize stagingOffset, vertexBytes, indexBytes, lodBytes;
    size_t lod;  // index into lodScratch_
  };
  std::vector<Pending> pending;
  VkDeviceSize total = 0;
  // Simplified index buffers for distant views, in parallel (half the triangles, 0.5 voxel error).
  std::vector<const ChunkMesh*> meshes;
  for (ChunkCoord c : coords) meshes.push_back(world.containsChunk(c) ? &mesh.mesh(world, c) : nullptr);
  if (lodScratch_.size() < meshes.size()) lodScratch_.resize(meshes.size());
  tbb::parallel_for(size_t(0), meshes.size(), [&](size_t i) {
    lodScratch_[i].clear();
    if (!meshes[i] || meshes[i]->empty()) return;
    if (eye) {
      glm::vec3 lo(coords[i].origin()), hi = lo + glm::vec3(float(kChunkEdge));
      if (glm::length(glm::clamp(*eye, lo, hi) - *eye) < lodDistance) return;
    }
    simplifyChunkMesh(*meshes[i], 0.4f, 0.5f, lodScratch_[i]);
  });
  size_t k = 0;
  for (ChunkCoord c : coords) {
    size_t lod = k++;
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
    VkDeviceSize lb = lodScratch_[lod].size() * sizeof(uint32_t);
    g.buffer =
        vk::createBuffer(ctx_, vb + ib + lb,
                         VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT |
                             VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                             (ctx_.bufferDeviceAddress() ? VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT : 0),
                         false);
    g.indexOffset = vb;
    g.indexCount = uint32_t(m.indices.size());
    g.lodIndexOffset = vb + ib;
    g.lodIndexCount = uint32_t(lodScratch_[lod].size());
    g.lo = g.hi = m.vertices[0].position;
    for (const MeshVertex& v : m.vertices)
      g.lo = glm::min(g.lo, v.position), g.hi = glm::max(g.hi, v.position);
    // Normal cone from the face normals.
    glm::vec3 sum(0.0f);
    for (size_t t = 0; t < m.indices.size(); t += 3) {
      glm::vec3 a = m.vertices[m.indices[t]].position, b = m.vertices[m.indices[t + 1]].position,
                c3 = m.vertices[m.indices[t + 2]].position;
      sum += glm::cross(b - a, c3 - a);
    }
    g.coneCos = -1.0f;
    if (glm::length(sum) > 1e-6f) {
      g.coneAxis = glm::normalize(sum);
      float minCos = 1.0f;
      for (size_t t = 0; t < m.indices.size(); t += 3) {
        glm::vec3 a = m.vertices[m.indices[t]].position, b = m.vertices[m.indices[t + 1]].position,
                  c3 = m.vertices[m.indices[t + 2]].position;
        glm::vec3 n = glm::cross(b - a, c3 - a);
        float len = glm::length(n);
        if (len > 1e-12f) minCos = std::min(minCos, glm::dot(n / len, g.coneAxis));
      }
      g.coneCos = minCos;
    }
    pending.push_back({&m, &g, total, vb, ib, lb, lod});
    total += vb + ib + lb;
  }
  if (pending.empty()) return;
  if (staging_.size < total) {
    vk::destroyBuffer(ctx_, staging_);
    staging_ = vk::createBuffer(ctx_, std::max<VkDeviceSize>(total, VkDeviceSize(1) << 20),
                                VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  }
  auto* dst = static_cast<uint8_t*>(staging_.mapped);
  for (const Pending& p : pending) {
    std::memcpy(dst + p.stagingOffset, p.mesh->vertices.data(), size_t(p.vertexBytes));
    std::memcpy(dst + p.stagingOffset + p.vertexBytes, p.mesh->indices.data(), size_t(p.indexBytes));
    std::memcpy(dst + p.stagingOffset + p.vertexBytes + p.indexBytes, lodScratch_[p.lod].data(),
                size_t(p.lodBytes));
  }
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    for (const Pending& p : pending) {
      VkBufferCopy region{p.stagingOffset, 0, p.vertexBytes + p.indexBytes + p.lodBytes};
      vkCmdCopyBuffer(cmd, staging_.buffer, p.gpu->buffer.buffer, 1, &region);
    }
  });
}

bool facesAwayFrom(const GpuChunk& c, glm::vec3 eye) {
  if (c.coneCos <= 0.0f) return false;
  // All normals within angle t of the axis face away from every view vector v = p - eye that is
  // within 90 - t degrees of the axis: dot(axis, v) / |v| > sin t. The numerator is linear in p,
  // so its minimum over the box is at a corner; bound |v| by its largest corner value.
  float minDot = 1e30f, maxLen = 0.0f;
  for (int i = 0; i < 8; ++i) {
    glm::vec3 p((i & 1) ? c.hi.x : c.lo.x, (i & 2) ? c.hi.y : c.lo.y, (i & 4) ? c.hi.z : c.lo.z);
    glm::vec3 v = p - eye;
    minDot = std::min(minDot, glm::dot(c.coneAxis, v));
    maxLen = std::max(maxLen, glm::length(v));
  }
  float sinT = std::sqrt(std::max(0.0f, 1.0f - c.coneCos * c.coneCos));
  return minDot > 0.0f && minDot > sinT * maxLen;
}

void GpuTerrain::bounds(glm::vec3* lo, glm::vec3* hi) const {
  *lo = glm::vec3(1e30f);
  *hi = glm::vec3(-1e30f);
  for (auto& [c, g] : chunks_) *lo = glm::min(*lo, g.lo), *hi = glm::max(*hi, g.hi);
  if (chunks_.empty()) *lo = *hi = glm::vec3(0.0f);
}

}  // namespace oe::render
