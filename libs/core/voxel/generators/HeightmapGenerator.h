#pragma once
// Terrain from a heightmap: bilinear heights, materials by slope and height.
#include <memory>
#include <vector>

#include "core/voxel/generators/Generator.h"

namespace oe {

struct HeightField {
  int width = 0, height = 0;
  std::vector<float> values;  // 0..1, rows top (north, -z) to bottom
};

// A heightmap as the source of a world: its samples and how they map to voxels. Kept with the
// scene (and in its file) so that the world is the field plus its edits, not a block of voxels.
struct HeightSource {
  HeightField field;
  float cellVoxels = 1.0f, heightVoxels = 64.0f;
};

// Pixel (i, j) sits at x = bounds.min.x + 1 + i * cell, z = bounds.min.z + 1 + j * cell; value v
// at y = bounds.min.y + 2 + v * heightVoxels (the floor face stays air, one voxel stays solid).
std::unique_ptr<Generator> makeHeightmapGenerator(const HeightField& field, float cellVoxels,
                                                  float heightVoxels, const Box& bounds);

// The generator of a source; it refers to source, which must outlive it.
std::unique_ptr<Generator> makeHeightmapGenerator(const HeightSource& source, const Box& bounds);

// The world box for a heightmap (chunk-aligned, x and z centred on 0), or an empty box if too large.
Box heightmapBounds(const HeightField& field, float cellVoxels, float heightVoxels);

}  // namespace oe
