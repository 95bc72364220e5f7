#include "core/mesh/MeshLod.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace oe {

void simplifyChunkMesh(const ChunkMesh& mesh, float targetRatio, float maxError, std::vector<uint32_t>& out) {
  out.resize(mesh.indices.size());
  if (mesh.indices.empty()) return;
  // meshoptimizer measures error relative to the mesh's extent.
  glm::vec3 lo = mesh.vertices[0].position, hi = lo;
  for (const MeshVertex& v : mesh.vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
  float extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-3f});
  size_t target = size_t(double(mesh.indices.size() / 3) * double(targetRatio)) * 3;
  size_t n = meshopt_simplify(out.data(), mesh.indices.data(), mesh.indices.size(), &mesh.vertices[0].position.x,
                              mesh.vertices.size(), sizeof(MeshVertex), target, maxError / extent,
                              meshopt_SimplifyLockBorder, nullptr);
  out.resize(n);
  if (n == 0) out = mesh.indices;
}

void simplifyMesh(ChunkMesh& mesh, float maxError, const std::function<bool(glm::vec3)>& keep) {
  if (mesh.indices.empty()) return;
  // The kept triangles get vertices of their own, three each: every edge of theirs is then a
  // border, which meshoptimizer locks, and so are the edges of the triangles next to them.
  thread_local ChunkMesh work;
  thread_local std::vector<uint32_t> copyOf, indices, remap;
  thread_local std::vector<MeshVertex> vertices;
  const auto original = uint32_t(mesh.vertices.size());
  work.vertices = mesh.vertices;
  work.indices = mesh.indices;
  copyOf.clear();
  for (size_t t = 0; t + 2 < work.indices.size(); t += 3) {
    uint32_t* tri = &work.indices[t];
    if (!keep(mesh.vertices[tri[0]].position) && !keep(mesh.vertices[tri[1]].position) &&
        !keep(mesh.vertices[tri[2]].position))
      continue;
    for (int k = 0; k < 3; ++k) {
      copyOf.push_back(tri[k]);
      work.vertices.push_back(mesh.vertices[tri[k]]);
      tri[k] = uint32_t(work.vertices.size() - 1);
    }
  }
  simplifyChunkMesh(work, 0.0f, maxError, indices);
  if (indices.size() == mesh.indices.size()) return;
  // Back to the shared vertices, then only those still used.
  for (uint32_t& i : indices)
    if (i >= original) i = copyOf[i - original];
  remap.assign(original, UINT32_MAX);
  vertices.clear();
  for (uint32_t& i : indices) {
    if (remap[i] == UINT32_MAX) remap[i] = uint32_t(vertices.size()), vertices.push_back(mesh.vertices[i]);
    i = remap[i];
  }
  mesh.vertices.swap(vertices);
  mesh.indices.swap(indices);
}

}  // namespace oe
