#include "core/mesh/MeshSkirt.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace oe {
namespace {

// Into the solid within the plane. Straight down under ground that faces up (and up over a ceiling):
// below a contour that is the graph of a height the strip then never leaves the solid, however
// the contour bends. Walls facing sideways hang their strip against the normal.
glm::vec3 skirtDirection(glm::vec3 normal, int axis) {
  if (normal.y >= 0.3f) return {0.0f, -1.0f, 0.0f};
  if (normal.y <= -0.3f) return {0.0f, 1.0f, 0.0f};
  glm::vec3 d = -normal;
  d[axis] = 0.0f;
  float len = glm::length(d);
  return len > 0.1f ? d / len : glm::vec3(0.0f, -1.0f, 0.0f);
}

}  // namespace

void addSkirts(ChunkMesh& mesh, const SkirtPlane* planes, int planeCount, float length) {
  const size_t triangles = mesh.indices.size() / 3;
  for (size_t t = 0; t < triangles; ++t)
    for (int e = 0; e < 3; ++e) {
      uint32_t ia = mesh.indices[3 * t + size_t(e)], ib = mesh.indices[3 * t + size_t((e + 1) % 3)];
      for (int p = 0; p < planeCount; ++p) {
        const SkirtPlane& pl = planes[p];
        // Most edges lie on no side plane: test before copying (the pushes below move vertices).
        if (mesh.vertices[ia].position[pl.axis] != pl.value ||
            mesh.vertices[ib].position[pl.axis] != pl.value)
          continue;
        MeshVertex a = mesh.vertices[ia], b = mesh.vertices[ib];
        MeshVertex a2 = a, b2 = b;
        a2.position += skirtDirection(a.normal, pl.axis) * length;
        b2.position += skirtDirection(b.normal, pl.axis) * length;
        auto ia2 = uint32_t(mesh.vertices.size());
        mesh.vertices.push_back(a2);
        mesh.vertices.push_back(b2);
        uint32_t ib2 = ia2 + 1;
        glm::vec3 n = glm::cross(b.position - a.position, b2.position - a.position);
        bool flip = n[pl.axis] * float(pl.outward) < 0.0f;
        uint32_t quad[6] = {ia, ib, ib2, ia, ib2, ia2};
        if (flip) {
          std::swap(quad[1], quad[2]);
          std::swap(quad[4], quad[5]);
        }
        mesh.indices.insert(mesh.indices.end(), quad, quad + 6);
      }
    }
}

}  // namespace oe
