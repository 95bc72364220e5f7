#pragma once
// Base for terrains built from a height per (x, z) column, with optional 3D features (caves,
// overhangs) applied where they can reach. Materials follow slope, height and depth.
#include "core/voxel/Materials.h"
#include "core/voxel/generators/Generator.h"

namespace oe {

class ColumnGenerator : public Generator {
 public:
  void generateChunk(ChunkCoord c, Chunk& out) const final;

 protected:
 public:
  ColumnGenerator(uint32_t seed, const Box& bounds) : seed_(seed), bounds_(bounds) {}

 protected:

  // Terrain height at a column, in voxels.
  virtual float height(float x, float z) const = 0;
  // Material of the top few voxels of a column with this height and slope (|gradient of height|).
  virtual MaterialId surfaceMaterial(float x, float z, float h, float slope) const = 0;
  // Whether 3D features may change any voxel within box.
  virtual bool has3D(const Box&) const { return false; }
  // Adjusts the signed distance (voxels, positive = solid) and material of voxel p.
  virtual void apply3D(IVec3, float&, MaterialId&) const {}

  uint32_t seed_;
  Box bounds_;
};

}  // namespace oe
