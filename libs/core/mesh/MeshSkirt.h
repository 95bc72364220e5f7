#pragma once
// Skirts: strips hung from a mesh's border into the solid, so that where two meshes of different
// levels of detail meet, the sliver between their borders is covered instead of open.
#include "core/mesh/ChunkMesh.h"

namespace oe {

// A plane of the mesh's boundary: coordinate `axis` (0 = x, 2 = z) equal to value; outward is the
// sign (+1 or -1) of the direction that leaves the mesh's region through it.
struct SkirtPlane {
  int axis = 0;
  float value = 0;
  int outward = 1;
};

// For every triangle edge lying in one of planes (both ends exactly on it), adds a quad that runs
// from the edge `length` voxels into the solid, within the plane (down under ground facing up), and
// faces outward. The new
// vertices copy the normal and material of the edge's ends, so the strip is shaded like the
// surface it continues.
void addSkirts(ChunkMesh& mesh, const SkirtPlane* planes, int planeCount, float length);

}  // namespace oe
