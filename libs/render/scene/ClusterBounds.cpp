#include "render/scene/ClusterBounds.h"

#include <algorithm>

#include <meshoptimizer.h>
#include <glm/geometric.hpp>

namespace oe::render {

std::vector<BackfaceCone> chunkCones(const ChunkMesh& m) {
  std::vector<BackfaceCone> cones;
  const float* positions = &m.vertices[0].position.x;
  for (size_t first = 0; first < m.indices.size(); first += 3 * kBoundsTriangles) {
    size_t count = std::min(m.indices.size() - first, 3 * kBoundsTriangles);
    meshopt_Bounds b = meshopt_computeClusterBounds(m.indices.data() + first, count, positions,
                                                    m.vertices.size(), sizeof(MeshVertex));
    BackfaceCone c;
    c.apex = {b.cone_apex[0], b.cone_apex[1], b.cone_apex[2]};
    c.axis = {b.cone_axis[0], b.cone_axis[1], b.cone_axis[2]};
    c.cutoff = b.cone_cutoff;
    cones.push_back(c);
  }
  return cones;
}

bool facesAway(const BackfaceCone& c, glm::vec3 eye) {
  // meshoptimizer's perspective test; its degenerate runs (wider than a hemisphere) have cutoff 1.
  if (c.cutoff >= 1.0f) return false;
  glm::vec3 v = c.apex - eye;
  float len = glm::length(v);
  return len > 0.0f && glm::dot(v / len, c.axis) >= c.cutoff;
}

glm::vec4 boundingSphere(const uint32_t* indices, size_t indexCount, const float* positions,
                         size_t vertexCount, size_t stride) {
  meshopt_Bounds b = meshopt_computeClusterBounds(indices, indexCount, positions, vertexCount, stride);
  return {b.center[0], b.center[1], b.center[2], b.radius * 1.001f + 1e-4f};
}

}  // namespace oe::render
