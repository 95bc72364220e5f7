#include <algorithm>

#include "render/passes/ComputeRaster.h"

namespace oe::render {
namespace {

constexpr uint32_t kKindTerrain = 0, kKindMesh = 1, kKindBillboard = 2;  // Draw::info.x in raster.glsl

glm::uvec2 split(VkDeviceAddress a) {
  return {uint32_t(a & 0xFFFFFFFFu), uint32_t(a >> 32)};
}

}  // namespace

void RasterLists::addTerrain(VkDeviceAddress vertexAddress, VkDeviceAddress indexAddress,
                             uint32_t triangleCount, glm::vec2 fade) {
  if (triangleCount == 0) return;
  uint32_t d = uint32_t(draws.size());
  glm::uvec2 v = split(vertexAddress), i = split(indexAddress);
  draws.push_back(
      {{kKindTerrain, 0, 0, 0}, {v.x, v.y, i.x, i.y}, glm::vec4(fade, 0.0f, 0.0f), glm::vec4(0.0f)});
  for (uint32_t t = 0; t < triangleCount; t += ComputeRaster::kBatchTriangles)
    batches.push_back({d, 0, t, std::min(ComputeRaster::kBatchTriangles, triangleCount - t)});
  triangles += triangleCount;
}

void RasterLists::addModels(const ModelPush& push, bool indexed, uint32_t indexCount, uint32_t firstIndex,
                            int32_t vertexOffset, uint32_t instances, uint32_t firstInstance,
                            uint32_t firstCluster, const std::function<bool(uint32_t instance)>& keep) {
  if (instances == 0) return;
  uint32_t d = uint32_t(draws.size());
  bool clusters = indexed && firstCluster != kNoClusters;
  draws.push_back(
      {{indexed ? kKindMesh : kKindBillboard, uint32_t(push.shape.x), firstIndex, uint32_t(vertexOffset)},
       glm::uvec4(clusters ? firstCluster : 0u, clusters ? 1u : 0u, 0u, 0u),
       push.draw,
       push.shape});
  if (indexed) {
    uint32_t tris = indexCount / 3;
    for (uint32_t n = 0; n < instances; ++n) {
      if (keep && !keep(firstInstance + n)) continue;
      for (uint32_t t = 0; t < tris; t += ComputeRaster::kBatchTriangles)
        batches.push_back({d, firstInstance + n, t, std::min(ComputeRaster::kBatchTriangles, tris - t)});
      triangles += tris;
    }
  } else {
    // Two triangles a quad: triangle t of a batch belongs to its instance + t / 2.
    constexpr uint32_t perBatch = ComputeRaster::kBatchTriangles / 2;
    for (uint32_t n = 0; n < instances; n += perBatch)
      batches.push_back({d, firstInstance + n, 0, 2 * std::min(perBatch, instances - n)});
    triangles += size_t(2) * instances;
  }
}

}  // namespace oe::render
