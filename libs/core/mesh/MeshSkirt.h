#pragma once
// Skirts: strips hung from a mesh's border into the solid, so that where two meshes of different
// levels of detail meet, the sliver between their borders is covered instead of open.
#include <functional>

#include <glm/vec3.hpp>

#include "core/mesh/ChunkMesh.h"

namespace oe {

// A plane of the mesh's boundary: coordinate `axis` (0 = x, 2 = z) equal to value; outward is the
// sign (+1 or -1) of the direction that leaves the mesh's region through it.
struct SkirtPlane {
  int axis = 0;
  float value = 0;
  int outward = 1;
};

// How far a strip may run from a border vertex p along dir (unit) before it would leave the solid,
// at most length: where the rock is thinner than a skirt (a cave just under the ground, a thin
// roof), the full length would poke out into the air on its other side.
using SkirtReach = std::function<float(glm::vec3 p, glm::vec3 dir, float length)>;

// For every triangle edge lying in one of planes (both ends exactly on it), adds a quad that runs
// from the edge `length` voxels into the solid (or as far as reach allows), within the plane (down
// under ground facing up), and faces outward. The new vertices copy the normal and material of the
// edge's ends, so the strip is shaded like the surface it continues.
void addSkirts(ChunkMesh& mesh, const SkirtPlane* planes, int planeCount, float length,
               const SkirtReach& reach = {});

}  // namespace oe
