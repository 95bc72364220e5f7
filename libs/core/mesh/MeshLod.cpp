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
  size_t n = meshopt_simplify(out.data(), mesh.indices.data(), mesh.indices.size(),
                              &mesh.vertices[0].position.x, mesh.vertices.size(), sizeof(MeshVertex), target,
                              maxError / extent, meshopt_SimplifyLockBorder, nullptr);
  out.resize(n);
  if (n == 0) out = mesh.indices;
}

void simplifyMesh(ChunkMesh& mesh, float maxError) {
  if (mesh.indices.empty()) return;
  thread_local std::vector<uint32_t> indices, remap;
  thread_local std::vector<MeshVertex> vertices;
  simplifyChunkMesh(mesh, 0.0f, maxError, indices);
  if (indices.size() == mesh.indices.size()) return;
  remap.assign(mesh.vertices.size(), UINT32_MAX);
  vertices.clear();
  for (uint32_t& i : indices) {
    if (remap[i] == UINT32_MAX) remap[i] = uint32_t(vertices.size()), vertices.push_back(mesh.vertices[i]);
    i = remap[i];
  }
  mesh.vertices.swap(vertices);
  mesh.indices.swap(indices);
}

}  // namespace oe
