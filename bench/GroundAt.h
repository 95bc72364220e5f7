#pragma once
// The height of a generated world's ground at a column, for placing benchmark cameras above it.
#include "core/voxel/generators/Generator.h"

namespace oe::bench {

// The top of the highest solid voxel of column (x, z), generating its chunks from the top down.
inline float groundAt(const Generator& g, const Box& b, int x, int z) {
  for (int cy = b.max.y / kChunkEdge - 1; cy >= b.min.y / kChunkEdge; --cy) {
    Chunk ch;
    g.generateChunk(chunkOf({x, cy * kChunkEdge, z}), ch);
    IVec3 l = localOf({x, 0, z});
    for (int y = kChunkEdge - 1; y >= 0; --y)
      if (ch.get(l.x, y, l.z).solid()) return float(cy * kChunkEdge + y + 1);
  }
  return float(b.min.y);
}

}  // namespace oe::bench
