#include "render/scene/GpuTerrain.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tbb/parallel_for.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace oe::render {

struct GpuTerrain::Pending {
  const ChunkMesh* mesh;
  GpuChunk* gpu;
  VkDeviceSize stagingOffset, vertexBytes, indexBytes, lodBytes;
  size_t lod;  // index into lodScratch_
};

GpuTerrain::~GpuTerrain() {
  clear();
  vk::destroyBuffer(ctx_, staging_);
}

void GpuTerrain::clear() {
  for (auto& [c, g] : chunks_) vk::destroyBuffer(ctx_, g.buffer);
  chunks_.clear();
  boundsKnown_ = false;
}

void GpuTerrain::buildLods(std::span<const ChunkMesh* const> meshes, std::span<const ChunkCoord> coords,
                           const glm::vec3* eye, float lodDistance) {
  // Half the triangles, 0.5 voxel error; in parallel.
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
}

GpuChunk GpuTerrain::createChunk(const ChunkMesh& m, size_t lodIndices) const {
  GpuChunk g;
  VkDeviceSize vb = m.vertices.size() * sizeof(MeshVertex), ib = m.indices.size() * sizeof(uint32_t);
  VkDeviceSize lb = lodIndices * sizeof(uint32_t);
  g.buffer =
      vk::createBuffer(ctx_, vb + ib + lb,
                       VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT |
                           VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                           (ctx_.bufferDeviceAddress() ? VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT : 0),
                       false);
  g.indexOffset = vb;
  g.indexCount = uint32_t(m.indices.size());
  g.lodIndexOffset = vb + ib;
  g.lodIndexCount = uint32_t(lodIndices);
  g.lo = g.hi = m.vertices[0].position;
  for (const MeshVertex& v : m.vertices) g.lo = glm::min(g.lo, v.position), g.hi = glm::max(g.hi, v.position);
  g.cones = chunkCones(m);
  return g;
}

void GpuTerrain::update(const World& world, const TerrainMesh& mesh, std::span<const ChunkCoord> named,
                        vk::DeletionQueue& retired, const glm::vec3* eye, float lodDistance) {
  // Each chunk once: a second upload of one would erase the entry the first still copies into.
  std::vector<ChunkCoord> coords(named.begin(), named.end());
  std::sort(coords.begin(), coords.end());
  coords.erase(std::unique(coords.begin(), coords.end()), coords.end());
  std::vector<const ChunkMesh*> meshes;
  for (ChunkCoord c : coords) meshes.push_back(world.containsChunk(c) ? &mesh.mesh(world, c) : nullptr);
  buildLods(meshes, coords, eye, lodDistance);
  replace(coords, meshes, retired);
}

void GpuTerrain::upload(std::span<const Item> named, vk::DeletionQueue& retired) {
  std::vector<Item> items(named.begin(), named.end());
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.key < b.key; });
  items.erase(
      std::unique(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.key == b.key; }),
      items.end());
  std::vector<ChunkCoord> coords;
  std::vector<const ChunkMesh*> meshes;
  for (const Item& i : items) {
    coords.push_back(i.key);
    meshes.push_back(i.mesh);
  }
  if (lodScratch_.size() < meshes.size()) lodScratch_.resize(meshes.size());
  for (size_t i = 0; i < meshes.size(); ++i) lodScratch_[i].clear();
  replace(coords, meshes, retired);
}

void GpuTerrain::replace(std::span<const ChunkCoord> coords, std::span<const ChunkMesh* const> meshes,
                         vk::DeletionQueue& retired) {
  std::vector<Pending> pending;
  VkDeviceSize total = 0;
  for (size_t k = 0; k < coords.size(); ++k) {
    auto it = chunks_.find(coords[k]);
    if (it != chunks_.end()) {
      vk::destroyLater(retired, ctx_, it->second.buffer);  // frames in flight may still draw it
      chunks_.erase(it);
      boundsKnown_ = false;
    }
    if (!meshes[k] || meshes[k]->empty()) continue;
    GpuChunk& g = chunks_[coords[k]] = createChunk(*meshes[k], lodScratch_[k].size());
    boundsKnown_ = false;
    VkDeviceSize vb = g.indexOffset, ib = g.lodIndexOffset - vb, lb = g.lodIndexCount * sizeof(uint32_t);
    pending.push_back({meshes[k], &g, total, vb, ib, lb, k});
    total += vb + ib + lb;
  }
  if (!pending.empty()) copyThroughStaging(pending, total);
}

void GpuTerrain::copyThroughStaging(const std::vector<Pending>& pending, VkDeviceSize total) {
  if (staging_.size < total) {
    vk::destroyBuffer(ctx_, staging_);  // only this object's finished uploads used it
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
  if (c.cones.empty()) return false;
  for (const BackfaceCone& cone : c.cones)
    if (!facesAway(cone, eye)) return false;
  return true;
}

void GpuTerrain::bounds(glm::vec3* lo, glm::vec3* hi) const {
  // Asked twice a frame (the depth maps' region and fit); the chunks change far less often.
  if (!boundsKnown_) {
    boundsLo_ = glm::vec3(1e30f), boundsHi_ = glm::vec3(-1e30f);
    for (auto& [c, g] : chunks_) boundsLo_ = glm::min(boundsLo_, g.lo), boundsHi_ = glm::max(boundsHi_, g.hi);
    if (chunks_.empty()) boundsLo_ = boundsHi_ = glm::vec3(0.0f);
    boundsKnown_ = true;
  }
  *lo = boundsLo_, *hi = boundsHi_;
}

}  // namespace oe::render
