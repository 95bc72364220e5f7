#pragma once
// The terrain of a region at one level of detail, for exporting it coarser than it is edited: a
// world of its own whose voxels are the level's samples (its voxel s is world voxel s * 2^level),
// meshed with Marching Cubes, the meshes scaled to world coordinates and cut to the region.
#include <memory>

#include "core/mesh/TerrainMesh.h"
#include "core/voxel/lod/LevelSource.h"

namespace oe {

struct LevelRegion {
  std::unique_ptr<World> samples;  // the level's samples about the region
  std::unique_ptr<TerrainMesh> mesh;
};

// The level's samples that a mesh of voxelBox reads (the box with an apron, in the source's
// bounds), in level-sample coordinates, chunk-aligned: what meshLevelRegion holds.
Box levelRegionSamples(const LevelSource& source, int level, const Box& voxelBox);

// level: 0 .. Generator::kMaxLevel. The triangles kept are those whose centroid lies in voxelBox.
LevelRegion meshLevelRegion(const LevelSource& source, int level, const Box& voxelBox);

}  // namespace oe
