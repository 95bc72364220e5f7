#pragma once
// Marching Cubes over one chunk: one vertex per crossed edge shared by the chunk's triangles,
// positions interpolated on the iso value, normals from the density gradient (central differences)
// and the material of the edge's solid end. Chunks read an apron from their neighbours, so the
// vertices and normals on a shared border are bit-identical in both chunks. Each vertex gets its
// ambient occlusion from the 26 neighbours (AmbientOcclusion), unless turned off.
#include "core/mesh/Mesher.h"

namespace oe {

class MarchingCubes final : public Mesher {
 public:
  // Samples read below and above the chunk on each axis: cells span [0, kChunkEdge] and the
  // gradient needs one more sample on each side.
  static constexpr int kPadLow = 1;
  static constexpr int kPadHigh = 2;
  static_assert(kPadLow <= kMaxMeshPadding && kPadHigh <= kMaxMeshPadding);

  // ambientOcclusion off: every vertex reads fully open (the surface alone, as other meshers make it).
  explicit MarchingCubes(bool ambientOcclusion = true) : ambientOcclusion_(ambientOcclusion) {}
  const char* name() const override { return "marching-cubes"; }
  void meshChunk(const World& world, ChunkCoord c, ChunkMesh& out) const override;

  // A chunk and the 26 around it, [z + 1][y + 1][x + 1]; nullptr reads as air.
  using Block = const Chunk* [3][3][3];
  // Meshes the middle chunk of a block of level chunks (Generator::generateLevelChunk): chunk c of
  // the field sampled every 2^level voxels. Vertices are in world voxels. Level 0 with a world's
  // chunks gives exactly meshChunk's mesh.
  static void meshLevelChunk(const Block& block, ChunkCoord c, int level, ChunkMesh& out,
                             bool ambientOcclusion = true);

 private:
  bool ambientOcclusion_;
};

}  // namespace oe
