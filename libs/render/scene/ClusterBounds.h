#pragma once
// Culling bounds of runs of triangles, from meshoptimizer (meshopt_computeClusterBounds): a
// bounding sphere, and a cone of directions from which every triangle of the run faces away.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/mesh/ChunkMesh.h"

namespace oe::render {

// Triangles a run: meshoptimizer bounds at most 512 at once.
inline constexpr size_t kBoundsTriangles = 256;

struct BackfaceCone {
  glm::vec3 apex{0.0f};
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
  float cutoff = 1.0f;  // 1 or more: too wide to ever cull
};

// The cones of a chunk's triangles, in runs of kBoundsTriangles.
std::vector<BackfaceCone> chunkCones(const ChunkMesh& mesh);
// True when every triangle of the run faces away from eye (back-face culling would drop them all).
bool facesAway(const BackfaceCone& cone, glm::vec3 eye);

// The bounding sphere (centre, radius) of `indexCount` indices into `positions`: `vertexCount`
// vertices, `stride` bytes apart. Padded against rounding in the shaders that test it.
glm::vec4 boundingSphere(const uint32_t* indices, size_t indexCount, const float* positions,
                         size_t vertexCount, size_t stride);

}  // namespace oe::render
