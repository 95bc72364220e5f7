#include "core/mesh/MeshSkirt.h"

#include <cassert>
#include <cmath>
#include <cstdint>
#include <vector>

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

void addSkirts(ChunkMesh& mesh, const SkirtPlane* planes, int planeCount, float length,
               const SkirtReach& reach) {
  // Which planes each vertex lies on (one bit each): most lie on none, so most edges are passed
  // over with two byte reads.
  assert(planeCount <= 8);  // a bit each
  const size_t vertexCount = mesh.vertices.size();
  thread_local std::vector<uint8_t> on;  // kept: skirts are added per chunk row, many times a frame
  on.assign(vertexCount, 0);
  bool any = false;
  for (size_t v = 0; v < vertexCount; ++v)
    for (int p = 0; p < planeCount; ++p)
      if (mesh.vertices[v].position[planes[p].axis] == planes[p].value) on[v] |= uint8_t(1 << p), any = true;
  if (!any) return;
  // Each vertex's reach along each plane axis, asked once: most border vertices end two edges.
  thread_local std::vector<float> reached;
  if (reach) reached.assign(2 * vertexCount, -1.0f);
  auto reachOf = [&](uint32_t v, int axis, glm::vec3 p, glm::vec3 dir) {
    if (!reach) return length;
    float& r = reached[2 * size_t(v) + (axis == 2)];
    if (r < 0.0f) r = reach(p, dir, length);
    return r;
  };
  const size_t triangles = mesh.indices.size() / 3;
  for (size_t t = 0; t < triangles; ++t)
    for (int e = 0; e < 3; ++e) {
      uint32_t ia = mesh.indices[3 * t + size_t(e)], ib = mesh.indices[3 * t + size_t((e + 1) % 3)];
      uint8_t both = on[ia] & on[ib];
      for (int p = 0; both != 0 && p < planeCount; ++p) {
        if (!(both & (1 << p))) continue;
        const SkirtPlane& pl = planes[p];
        MeshVertex a = mesh.vertices[ia], b = mesh.vertices[ib];  // copies: the pushes move them
        MeshVertex a2 = a, b2 = b;
        glm::vec3 da = skirtDirection(a.normal, pl.axis), db = skirtDirection(b.normal, pl.axis);
        a2.position += da * reachOf(ia, pl.axis, a.position, da);
        b2.position += db * reachOf(ib, pl.axis, b.position, db);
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
