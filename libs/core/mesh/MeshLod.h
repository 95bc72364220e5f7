#pragma once
// Simplified index buffers of chunk meshes for distant rendering. The chunk's border vertices are
// locked, so a simplified chunk meets its full-detail neighbours without cracks.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/mesh/ChunkMesh.h"

namespace oe {

// Writes to out an index buffer over mesh.vertices with about targetRatio of the triangles, moving
// the surface by at most maxError voxels; out is the full index buffer if that cannot be reached.
void simplifyChunkMesh(const ChunkMesh& mesh, float targetRatio, float maxError, std::vector<uint32_t>& out);
// Simplifies mesh in place as far as maxError voxels allow, its border vertices kept, and drops
// the vertices no triangle uses any more. The triangles with a vertex `keep` passes stay exactly
// as they are (the band along a level-of-detail node's sides, whose seams were made to match).
void simplifyMesh(ChunkMesh& mesh, float maxError, const std::function<bool(glm::vec3)>& keep);

}  // namespace oe
