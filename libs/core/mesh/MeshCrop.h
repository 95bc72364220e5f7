#pragma once
// Cutting a chunk mesh to a box (for exporting a region of a world): whole triangles are kept or
// dropped, so the cut follows the mesh's own edges, within a voxel of the box.
#include <glm/vec3.hpp>

#include "core/mesh/ChunkMesh.h"

namespace oe {

// Keeps the triangles whose centroid lies inside [lo, hi] and only the vertices they use.
void cropMesh(ChunkMesh& mesh, glm::vec3 lo, glm::vec3 hi);

}  // namespace oe
