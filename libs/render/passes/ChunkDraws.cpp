#include "render/passes/ChunkDraws.h"

#include <algorithm>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "render/passes/SceneBindings.h"

namespace oe::render {

void chunksInMap(const GpuTerrain& terrain, const glm::mat4& orthoViewProj, std::vector<ChunkDraw>& out) {
  out.clear();
  for (auto& [c, g] : terrain.chunks()) {
    // The box's corners in the map (an orthographic view: no division by w).
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (int i = 0; i < 8; ++i) {
      glm::vec3 corner((i & 1) ? g.hi.x : g.lo.x, (i & 2) ? g.hi.y : g.lo.y, (i & 4) ? g.hi.z : g.lo.z);
      glm::vec2 p(orthoViewProj * glm::vec4(corner, 1.0f));
      lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    if (hi.x >= -1.0f && lo.x <= 1.0f && hi.y >= -1.0f && lo.y <= 1.0f) out.push_back({0.0f, &g, false, c});
  }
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
    out.push_back({d, &g, d > lodDistance && g.lodIndexCount > 0, c});
  }
  std::sort(out.begin(), out.end(),
            [](const ChunkDraw& a, const ChunkDraw& b) { return a.distance < b.distance; });
  for (const ChunkDraw& d : out) {
    stats.chunksDrawn++;
    stats.chunksSimplified += d.simplified ? 1 : 0;
    stats.trianglesDrawn += d.indexCount() / 3;
  }
}

void drawChunks(VkCommandBuffer cmd, std::span<const ChunkDraw> draws, VkPipelineLayout fadeLayout) {
  glm::vec2 pushed(-1.0f);
  for (const ChunkDraw& d : draws) {
    if (fadeLayout != VK_NULL_HANDLE && d.fade != pushed) {
      glm::vec4 fade(d.fade, 0.0f, 0.0f);
      vkCmdPushConstants(cmd, fadeLayout, kPushStages, kTerrainFadeOffset, sizeof fade, &fade);
      pushed = d.fade;
    }
    VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &d.chunk->buffer.buffer, &zero);
    vkCmdBindIndexBuffer(cmd, d.chunk->buffer.buffer, d.indexOffset(), VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, d.indexCount(), 1, 0, 0, 0);
  }
}

}  // namespace oe::render
