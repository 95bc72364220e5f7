#pragma once
// The terrain field at any level of detail. Level k samples every 2^k voxels (see
// Generator::generateLevelChunk): unedited ground comes straight from the generator, and where the
// world holds edited chunks, from their voxels (point samples, so a coarse level is a subset of the
// samples of every finer one). Voxels outside the bounds, and on their minimum faces, are air,
// as in a generated world (unless an edit filled them).
#include "core/voxel/World.h"
#include "core/voxel/generators/Generator.h"

namespace oe {

class LevelSource {
 public:
  // generator: may be null when the world holds everything (then edits is required and every
  // voxel comes from it). edits: may be null for a world nobody edited. Both outlive the source.
  LevelSource(const Generator* generator, const Box& bounds, const World* edits);

  const Box& bounds() const { return bounds_; }
  // Fills level chunk c of level (0 <= level <= Generator::kMaxLevel). Safe to call concurrently.
  void levelChunk(int level, ChunkCoord c, Chunk& out) const;
  // The level chunks (half-open, in level chunk coordinates) that hold samples inside the bounds.
  Box levelChunkBox(int level) const;
  // Brings a level chunk made earlier up to date after edits inside voxelBox: its samples there
  // are read again from the world's edited chunks (what levelChunk would make now, cheaper).
  void refreshEdits(int level, ChunkCoord c, const Box& voxelBox, Chunk& chunk) const;

 private:
  void overlayEdits(int level, ChunkCoord c, Chunk& out, const Box* within = nullptr) const;
  void clipToBounds(int level, ChunkCoord c, Chunk& out) const;

  const Generator* generator_;
  Box bounds_;
  const World* edits_;
};

}  // namespace oe
