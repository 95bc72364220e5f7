#pragma once
// The terrain's chunk meshes on the GPU: one buffer per chunk (vertices, then indices) and its
// bounds. Only chunks named in an update are re-uploaded, all in one submission, so every changed
// chunk shows its new mesh in the same frame.
#include <span>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "core/mesh/MeshLod.h"
#include "core/mesh/TerrainMesh.h"
#include "render/scene/ClusterBounds.h"
#include "render/vk/DeletionQueue.h"
#include "render/vk/GpuResources.h"

namespace oe::render {

struct GpuChunk {
  vk::Buffer buffer;
  VkDeviceSize indexOffset = 0;
  uint32_t indexCount = 0;
  VkDeviceSize lodIndexOffset = 0;  // simplified indices for distant views (same vertices)
  uint32_t lodIndexCount = 0;
  glm::vec3 lo{0.0f}, hi{0.0f};     // bounds of the mesh's vertices
  std::vector<BackfaceCone> cones;  // of its triangles in runs (ClusterBounds.h)
};

// True when every triangle of the chunk faces away from eye, so back-face culling would drop
// them all. Conservative: may return false for a chunk that is in fact entirely back-facing.
bool facesAwayFrom(const GpuChunk& c, glm::vec3 eye);

class GpuTerrain {
 public:
  explicit GpuTerrain(const vk::VulkanContext& ctx) : ctx_(ctx) {}
  ~GpuTerrain();

  // Uploads the current meshes of `chunks` in one submission and waits for it. The buffers they
  // replace go to `retired`, which the caller flushes once no frame in flight can read them.
  // Simplified index buffers are built only for chunks at least lodDistance from eye (all when
  // eye is null): edits happen near the camera, and there simplification would only cost time.
  void update(const World& world, const TerrainMesh& mesh, std::span<const ChunkCoord> chunks,
              vk::DeletionQueue& retired, const glm::vec3* eye = nullptr, float lodDistance = 0.0f);
  // Meshes under keys the caller chooses (the level-of-detail nodes, say), uploaded as update does
  // but never simplified: a null or empty mesh removes its key. Of items with one key, the first wins.
  struct Item {
    ChunkCoord key;
    const ChunkMesh* mesh;
  };
  void upload(std::span<const Item> items, vk::DeletionQueue& retired);
  void clear();

  const std::unordered_map<ChunkCoord, GpuChunk, ChunkCoordHash>& chunks() const { return chunks_; }
  // Bounds of everything uploaded (empty box when nothing is).
  void bounds(glm::vec3* lo, glm::vec3* hi) const;

 private:
  struct Pending;  // a chunk's mesh on its way through the staging buffer
  // Fills lodScratch_[i] with the simplified indices of meshes[i] where it is far enough from eye.
  void buildLods(std::span<const ChunkMesh* const> meshes, std::span<const ChunkCoord> coords,
                 const glm::vec3* eye, float lodDistance);
  // Replaces the buffers of coords[k] by meshes[k] (lodScratch_[k] their simplified indices).
  void replace(std::span<const ChunkCoord> coords, std::span<const ChunkMesh* const> meshes,
               vk::DeletionQueue& retired);
  // A device buffer for the mesh and its simplified indices, with its bounds.
  GpuChunk createChunk(const ChunkMesh& mesh, size_t lodIndices) const;
  void copyThroughStaging(const std::vector<Pending>& pending, VkDeviceSize total);

  const vk::VulkanContext& ctx_;
  std::unordered_map<ChunkCoord, GpuChunk, ChunkCoordHash> chunks_;
  vk::Buffer staging_;
  std::vector<std::vector<uint32_t>> lodScratch_;
  mutable glm::vec3 boundsLo_{0.0f}, boundsHi_{0.0f};  // of chunks_, while boundsKnown_
  mutable bool boundsKnown_ = false;
};

}  // namespace oe::render
