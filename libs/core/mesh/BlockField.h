#pragma once
// The density field of a block of level chunks (the 3x3x3 around one that Marching Cubes meshes)
// between its samples: for questions about the solid near a mesh, such as how far a skirt may reach.
#include <glm/vec3.hpp>

#include "core/mesh/MarchingCubes.h"

namespace oe {

class BlockField {
 public:
  // block around level chunk c of `level` (MarchingCubes::meshLevelChunk's arguments); outlives this.
  BlockField(const MarchingCubes::Block& block, ChunkCoord c, int level);
  // The density at p (world voxels), trilinear between samples; air outside the block.
  float density(glm::vec3 p) const;
  // How far from p along dir (unit) the field stays solid, at most length: three quarters of the
  // way to where it first turns to air (so what reaches that far stays inside), or length.
  float solidReach(glm::vec3 p, glm::vec3 dir, float length) const;

 private:
  float sample(int x, int y, int z) const;  // sample (x, y, z) counted from the middle chunk's first

  const MarchingCubes::Block& block_;
  glm::vec3 origin_;  // world voxel of the middle chunk's first sample
  float step_;        // voxels between samples
};

}  // namespace oe
