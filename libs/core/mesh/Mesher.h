#pragma once
// Strategy interface for turning voxels into triangles.
#include "core/mesh/ChunkMesh.h"
#include "core/voxel/World.h"

namespace oe {

class Mesher {
 public:
  virtual ~Mesher() = default;
  virtual const char* name() const = 0;
  // Meshes chunk c of world into out (cleared first; its capacity is reused). Reads up to
  // kMeshReach voxels beyond the chunk (the surface itself at most kMaxMeshPadding). Safe to call
  // concurrently for different outputs.
  virtual void meshChunk(const World& world, ChunkCoord c, ChunkMesh& out) const = 0;
};

}  // namespace oe
