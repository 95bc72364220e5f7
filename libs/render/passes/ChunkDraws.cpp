#include "render/passes/ChunkDraws.h"

#include <algorithm>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace oe::render {

void allChunks(const GpuTerrain& terrain, std::vector<ChunkDraw>& out) {
  out.clear();
  for (auto& [c, g] : terrain.chunks()) out.push_back({0.0f, &g, false});
}

void visibleChunks(const GpuTerrain& terrain, const Frustum& frustum, glm::vec3 eye, float lodDistance,
                   std::vector<ChunkDraw>& out, FrameStats& stats) {
  out.clear();
  for (auto& [c, g] : terrain.chunks()) {
    if (!frustum.intersectsBox(g.lo, g.hi) || facesAwayFrom(g, eye)) {
      stats.chunksCulled++;
      continue;
    }
    // Distance from the eye to the nearest point of the chunk's box.
    float d = glm::length(glm::clamp(eye, g.lo, g.hi) - eye);
    out.push_back({d, &g, d > lodDistance && g.lodIndexCount > 0});
  }
  std::sort(out.begin(), out.end(),
            [](const ChunkDraw& a, const ChunkDraw& b) { return a.distance < b.distance; });
  for (const ChunkDraw& d : out) {
    stats.chunksDrawn++;
    stats.chunksSimplified += d.simplified ? 1 : 0;
    stats.trianglesDrawn += d.indexCount() / 3;
  }
}

void drawChunks(VkCommandBuffer cmd, std::span<const ChunkDraw> draws) {
  for (const ChunkDraw& d : draws) {
    VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &d.chunk->buffer.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, d.chunk->buffer.buffer, d.indexOffset(), VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, d.indexCount(), 1, 0, 0, 0);
  }
}

}  // namespace oe::render
