#pragma once
// Base for terrains built from a height per (x, z) column, with optional 3D features (caves,
// overhangs) applied where they can reach. Materials follow slope, height and depth.
#include <limits>

#include "core/voxel/Materials.h"
#include "core/voxel/generators/Generator.h"

namespace oe {

class ColumnGenerator : public Generator {
 public:
  ColumnGenerator(uint32_t seed, const Box& bounds);
  void generateLevelChunk(ChunkCoord c, int level, Chunk& out) const final;

 protected:
  // Terrain height at a column, in voxels.
  virtual float height(float x, float z) const = 0;
  // Material of the top few voxels of a column with this height and slope (|gradient of height|).
  virtual MaterialId surfaceMaterial(float x, float z, float h, float slope) const = 0;
  // Whether 3D features may change any voxel within box.
  virtual bool has3D(const Box&) const { return false; }
  // The coarsest level that still shows the 3D features. Coarser levels leave out features
  // narrower than their cells, as a filtered field would, instead of sampling them as noise.
  virtual int coarsest3DLevel() const { return kMaxLevel; }
  // How deep under the surface (voxels, straight down) 3D features reach: apply3D is not asked
  // below that, and a chunk wholly deeper is solid rock at once.
  virtual float featureDepth() const { return std::numeric_limits<float>::infinity(); }
  // Adjusts the signed distance (voxels, positive = solid) and material of voxel p.
  // depth: the voxel's depth straight down under its column's surface (negative above it).
  virtual void apply3D(IVec3, float /*depth*/, float& /*dist*/, MaterialId& /*m*/) const {}

  uint32_t seed_;
  Box bounds_;

 private:
  struct Columns;
  const Columns& columns(int level, int cx, int cz) const;
  uint64_t id_;  // unique per generator made, so a thread's cached columns never outlive theirs
};

}  // namespace oe
