#include "core/io/scenefile/GeneratorProbe.h"

#include <vector>

#include <tbb/parallel_for.h>

#include "core/util/Hash.h"
#include "core/voxel/generators/Generator.h"

namespace oe::scenefile {

int64_t generatorProbe(const Box& bounds, const Generator& generator) {
  const Box cb{bounds.min / kChunkEdge, bounds.max / kChunkEdge};
  IVec3 n = cb.size();
  // The centre column and four around it, every chunk from the bottom of the world to the top.
  const int at[5][2] = {{2, 2}, {1, 1}, {3, 1}, {1, 3}, {3, 3}};
  std::vector<ChunkCoord> probe;
  for (auto [qx, qz] : at)
    for (int y = cb.min.y; y < cb.max.y; ++y)
      probe.push_back({cb.min.x + n.x * qx / 4, y, cb.min.z + n.z * qz / 4});
  std::vector<uint64_t> hashes(probe.size());
  tbb::parallel_for(size_t(0), probe.size(), [&](size_t i) {
    Chunk ch;
    generateWorldChunk(bounds, generator, probe[i], ch);
    Hasher h;
    h.add(IVec3(probe[i].x, probe[i].y, probe[i].z));
    Voxel v;
    if (ch.allEqual(&v))
      h.addBytes(&v, sizeof v);
    else
      h.addBytes(ch.rawBytes(), 2 * size_t(kChunkVoxels));
    hashes[i] = h.value();
  });
  Hasher all;
  for (uint64_t h : hashes) all.add(h);
  return int64_t(all.value());
}

}  // namespace oe::scenefile
