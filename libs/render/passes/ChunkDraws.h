#pragma once
// Which uploaded terrain chunks a pass draws, and drawing them (one indexed draw a chunk).
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/pick/Frustum.h"
#include "render/FrameParams.h"
#include "render/scene/GpuTerrain.h"

namespace oe::render {

struct ChunkDraw {
  float distance;
  const GpuChunk* chunk;
  bool simplified;  // its simplified indices
  ChunkCoord key{};
  // The pixels drawn: those whose ordered-dither threshold lies in [x, y) (LodFades::window).
  glm::vec2 fade{0.0f, 1.0f};
  VkDeviceSize indexOffset() const { return simplified ? chunk->lodIndexOffset : chunk->indexOffset; }
  uint32_t indexCount() const { return simplified ? chunk->lodIndexCount : chunk->indexCount; }
};

// The uploaded chunks in full detail whose boxes overlap the rectangle an orthographic view
// (the shadow or sky map's) covers, whatever their depth in it.
void chunksInMap(const GpuTerrain& terrain, const glm::mat4& orthoViewProj, std::vector<ChunkDraw>& out);
// The chunks seen from eye through the frustum that do not wholly face away, nearest first (so
// the depth test rejects hidden fragments before shading them), simplified beyond lodDistance;
// counted into stats.
void visibleChunks(const GpuTerrain& terrain, const Frustum& frustum, glm::vec3 eye, float lodDistance,
                   std::vector<ChunkDraw>& out, FrameStats& stats);
// Binds each chunk's buffer and draws it (the pipeline and its constants are bound). With
// fadeLayout (the terrain pipeline's), each draw's fade is pushed first, as TerrainPush in
// terrain.frag.
void drawChunks(VkCommandBuffer cmd, std::span<const ChunkDraw> draws,
                VkPipelineLayout fadeLayout = VK_NULL_HANDLE);

}  // namespace oe::render
