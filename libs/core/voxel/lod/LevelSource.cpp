#include "core/voxel/lod/LevelSource.h"

#include <cassert>

namespace oe {
namespace {
constexpr int ceilDiv(int a, int b) {
  return -floorDiv(-a, b);
}

// Rescales a level 0 density to the units of a level's spacing.
int8_t toLevel(int8_t density, int step) {
  if (step == 1 || density == kDensityAir || density == kDensitySolid) return density;
  return quantizeDensity(float(density) / float(kDensityScale) / float(step));
}
}  // namespace

LevelSource::LevelSource(const Generator* generator, const Box& bounds, const World* edits)
    : generator_(generator), bounds_(bounds), edits_(edits) {
  assert(generator || edits);
  assert(!edits || edits->bounds() == bounds);
}

Box LevelSource::levelChunkBox(int level) const {
  int span = kChunkEdge << level;
  Box b;
  for (int i = 0; i < 3; ++i) {
    b.min[i] = floorDiv(bounds_.min[i], span);
    b.max[i] = ceilDiv(bounds_.max[i], span);
  }
  return b;
}

void LevelSource::levelChunk(int level, ChunkCoord c, Chunk& out) const {
  assert(level >= 0 && level <= Generator::kMaxLevel);
  if (!levelChunkBox(level).contains({c.x, c.y, c.z})) return out.fill(kAirVoxel);
  if (generator_)
    generator_->generateLevelChunk(c, level, out);
  else
    out.fill(kAirVoxel);
  clipToBounds(level, c, out);
  overlayEdits(level, c, out);  // after the clip: an edit may fill the minimum faces
  out.solidCounts();            // while its samples are in the cache (the meshes' occlusion)
}

void LevelSource::refreshEdits(int level, ChunkCoord c, const Box& voxelBox, Chunk& chunk) const {
  overlayEdits(level, c, chunk, &voxelBox);
}

// Replaces the samples that fall in edited chunks of the world (and in *within, if given) by the
// world's voxels.
void LevelSource::overlayEdits(int level, ChunkCoord c, Chunk& out, const Box* within) const {
  if (!edits_) return;
  const int step = 1 << level;
  IVec3 lo = c.origin() * step, hi = lo + IVec3(kChunkEdge * step);
  Box part = Box{lo, hi}.intersect(bounds_);
  if (within) part = part.intersect(*within);
  if (part.empty()) return;
  ChunkCoord c0 = chunkOf(part.min), c1 = chunkOf(part.max - IVec3(1));
  for (int cz = c0.z; cz <= c1.z; ++cz)
    for (int cy = c0.y; cy <= c1.y; ++cy)
      for (int cx = c0.x; cx <= c1.x; ++cx) {
        ChunkCoord w{cx, cy, cz};
        if (generator_ && !edits_->isEdited(w)) continue;
        const Chunk& src = *edits_->chunk(w);
        if (level == 0 && w == c && part == Box{lo, hi}) {  // the whole chunk: a copy
          out = src;  // where it was not written, the generator's voxels: the same samples
          continue;
        }
        // The samples of this level chunk inside what was written of world chunk w (beyond it
        // the generator's own samples stay): multiples of step from lo.
        Box written = generator_ ? edits_->editedBox(w) : Box{w.origin(), w.origin() + IVec3(kChunkEdge)};
        Box take = written.intersect(part);
        if (take.empty()) continue;
        IVec3 s0, s1;
        for (int i = 0; i < 3; ++i) {
          s0[i] = ceilDiv(take.min[i] - lo[i], step);
          s1[i] = ceilDiv(take.max[i] - lo[i], step);
        }
        IVec3 wlo = w.origin();
        for (int z = s0.z; z < s1.z; ++z)
          for (int y = s0.y; y < s1.y; ++y)
            for (int x = s0.x; x < s1.x; ++x) {
              IVec3 p = lo + IVec3(x, y, z) * step - wlo;
              Voxel v = src.get(p.x, p.y, p.z);
              v.density = toLevel(v.density, step);
              out.set(x, y, z, v);
            }
      }
  out.compact();
}

// Samples outside the bounds, or on their minimum faces, become air.
void LevelSource::clipToBounds(int level, ChunkCoord c, Chunk& out) const {
  const int step = 1 << level;
  IVec3 lo = c.origin() * step;
  Box inner{bounds_.min + IVec3(1), bounds_.max};  // strictly inside the minimum faces
  Box samples{lo, lo + IVec3((kChunkEdge - 1) * step + 1)};
  if (inner.contains(samples.min) && inner.contains(samples.max - IVec3(1))) return;
  if (out.isUniform() && out.uniformValue().density == kDensityAir) return;
  for (int z = 0; z < kChunkEdge; ++z)
    for (int y = 0; y < kChunkEdge; ++y)
      for (int x = 0; x < kChunkEdge; ++x) {
        if (inner.contains(lo + IVec3(x, y, z) * step)) continue;
        Voxel v = out.get(x, y, z);
        if (v.density != kDensityAir) out.set(x, y, z, {kDensityAir, v.material});
      }
  out.compact();
}

}  // namespace oe
