#include "core/pick/TerrainPick.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/pick/RayShapes.h"

namespace oe {
namespace {

// Nearest triangle hit of one chunk's mesh with t in [tMin, tMax].
std::optional<TerrainHit> hitChunk(const ChunkMesh& m, ChunkCoord c, const Ray& ray, float tMin, float tMax) {
  std::optional<TerrainHit> best;
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    glm::vec3 a = m.vertices[m.indices[i]].position, b = m.vertices[m.indices[i + 1]].position,
              d = m.vertices[m.indices[i + 2]].position;
    glm::vec3 n = glm::cross(b - a, d - a);
    if (glm::dot(n, ray.direction) >= 0.0f) continue;  // back faces are culled when rendering too
    auto t = intersectTriangle(ray, a, b, d);
    if (!t || *t < tMin || *t > tMax || (best && *t >= best->distance)) continue;
    n = glm::normalize(n);
    best = TerrainHit{ray.origin + ray.direction * *t, n, *t, c};
  }
  return best;
}

}  // namespace

std::optional<TerrainHit> pickTerrain(const World& world, const TerrainMesh& mesh, const Ray& ray, float maxDistance) {
  const glm::vec3 dir = ray.direction;
  if (!std::isfinite(dir.x + dir.y + dir.z + ray.origin.x + ray.origin.y + ray.origin.z) || !(maxDistance > 0.0f))
    return std::nullopt;
  // Clip the ray to the world box, then walk its chunks.
  glm::vec3 lo(world.bounds().min), hi(world.bounds().max);
  auto entry = intersectBox(ray, lo, hi);
  if (!entry || *entry > maxDistance) return std::nullopt;
  float t = *entry;
  glm::vec3 p = ray.origin + dir * (t + 1e-4f);
  IVec3 cell(int(std::floor(p.x)) >> kChunkShift, int(std::floor(p.y)) >> kChunkShift, int(std::floor(p.z)) >> kChunkShift);
  IVec3 step;
  glm::vec3 tNext, tDelta;
  for (int i = 0; i < 3; ++i) {
    step[i] = dir[i] > 0 ? 1 : -1;
    float edge = float((cell[i] + (dir[i] > 0 ? 1 : 0)) * kChunkEdge);
    tDelta[i] = std::fabs(dir[i]) > 1e-12f ? float(kChunkEdge) / std::fabs(dir[i]) : INFINITY;
    tNext[i] = std::fabs(dir[i]) > 1e-12f ? (edge - ray.origin[i]) / dir[i] : INFINITY;
  }
  const Box& cb = world.chunkBox();
  while (t <= maxDistance && cb.contains(cell)) {
    float tExit = std::min(tNext.x, std::min(tNext.y, tNext.z));
    ChunkCoord c{cell.x, cell.y, cell.z};
    const ChunkMesh& m = mesh.mesh(world, c);
    if (!m.empty()) {
      // Triangles on a shared face may belong to either chunk: allow a small overlap.
      auto hit = hitChunk(m, c, ray, 0.0f, std::min(tExit + 1e-3f, maxDistance));
      if (hit && hit->distance >= t - 1e-3f) return hit;
    }
    int axis = tNext.x < tNext.y ? (tNext.x < tNext.z ? 0 : 2) : (tNext.y < tNext.z ? 1 : 2);
    cell[axis] += step[axis];
    t = tNext[axis];
    tNext[axis] += tDelta[axis];
  }
  return std::nullopt;
}

}  // namespace oe
