#pragma once
// The meshes of all chunks of a world, kept up to date by remeshing dirty chunks in parallel.
#include <vector>

#include "core/mesh/Mesher.h"
#include "core/util/Progress.h"

namespace oe {

class TerrainMesh {
 public:
  explicit TerrainMesh(const World& world) : meshes_(world.chunkCount()) {}

  // Remeshes every dirty chunk of world with mesher, in parallel (oneTBB), and clears their dirty
  // flags. Returns the chunks remeshed; their new meshes all become visible when this returns.
  // A cancelled progress leaves chunks unmeshed (for a mesh that is about to be dropped).
  std::vector<ChunkCoord> update(World& world, const Mesher& mesher, Progress* progress = nullptr);

  const ChunkMesh& mesh(const World& world, ChunkCoord c) const { return meshes_[world.chunkIndex(c)]; }
  // For changes after meshing (a cut to a region); the next update of the chunk replaces it.
  ChunkMesh& mesh(const World& world, ChunkCoord c) { return meshes_[world.chunkIndex(c)]; }
  const std::vector<ChunkMesh>& meshes() const { return meshes_; }
  size_t triangleCount() const;
  size_t vertexCount() const;

 private:
  std::vector<ChunkMesh> meshes_;
};

}  // namespace oe
