#include "core/mesh/MeshCrop.h"

#include <glm/vector_relational.hpp>

namespace oe {

void cropMesh(ChunkMesh& m, glm::vec3 lo, glm::vec3 hi) {
  constexpr uint32_t kUnused = ~0u;
  std::vector<uint32_t> remap(m.vertices.size(), kUnused);
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const uint32_t* tri = &m.indices[t];
    glm::vec3 c =
        (m.vertices[tri[0]].position + m.vertices[tri[1]].position + m.vertices[tri[2]].position) / 3.0f;
    if (glm::any(glm::lessThan(c, lo)) || glm::any(glm::greaterThan(c, hi))) continue;
    for (int k = 0; k < 3; ++k) {
      uint32_t& to = remap[tri[k]];
      if (to == kUnused) {
        to = uint32_t(vertices.size());
        vertices.push_back(m.vertices[tri[k]]);
      }
      indices.push_back(to);
    }
  }
  m.vertices = std::move(vertices);
  m.indices = std::move(indices);
}

}  // namespace oe
