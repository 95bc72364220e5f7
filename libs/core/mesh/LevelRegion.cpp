#include "core/mesh/LevelRegion.h"

#include <algorithm>

#include <tbb/parallel_for.h>

#include "core/mesh/AmbientOcclusion.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/MeshCrop.h"

namespace oe {
Box levelRegionSamples(const LevelSource& source, int level, const Box& voxelBox) {
  const int step = 1 << level;
  Box chunks = source.levelChunkBox(level);
  Box out;
  for (int i = 0; i < 3; ++i) {
    // The samples the kept vertices' meshing reads on each side (the ambient occlusion's lattice
    // point beyond a vertex and its boxes; beyond the mesher's apron), whole chunks.
    constexpr int kApron = kOcclusionReach + AmbientOcclusion::kLatticeStep;
    int lo = floorDiv(voxelBox.min[i], step) - kApron, hi = floorDiv(voxelBox.max[i] - 1, step) + 1 + kApron;
    out.min[i] = std::max(floorDiv(lo, kChunkEdge), chunks.min[i]) * kChunkEdge;
    out.max[i] = std::min(floorDiv(hi, kChunkEdge) + 1, chunks.max[i]) * kChunkEdge;
  }
  return out;
}

LevelRegion meshLevelRegion(const LevelSource& source, int level, const Box& voxelBox) {
  LevelRegion r;
  r.samples = std::make_unique<World>(levelRegionSamples(source, level, voxelBox));
  World& w = *r.samples;
  tbb::parallel_for(size_t(0), w.chunkCount(), [&](size_t i) {
    ChunkCoord c = w.chunkAt(i);
    source.levelChunk(level, c, *w.chunk(c));  // level chunk c holds samples c.origin() + (0..31)
  });
  w.markAllDirty();
  r.mesh = std::make_unique<TerrainMesh>(w);
  r.mesh->update(w, MarchingCubes());
  const float step = float(1 << level);
  for (size_t i = 0; i < w.chunkCount(); ++i) {
    ChunkMesh& m = r.mesh->mesh(w, w.chunkAt(i));
    for (MeshVertex& v : m.vertices) v.position *= step;
    cropMesh(m, glm::vec3(voxelBox.min), glm::vec3(voxelBox.max));
  }
  return r;
}

}  // namespace oe
