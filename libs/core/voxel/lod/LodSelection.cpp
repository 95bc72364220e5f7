#include "core/voxel/lod/LodSelection.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace oe {
namespace {

float distanceToNode(const LodNode& n, const Box& bounds, glm::vec3 p) {
  float w = float(n.width());
  glm::vec3 lo(float(n.minX()), float(bounds.min.y), float(n.minZ()));
  glm::vec3 hi(lo.x + w, float(bounds.max.y), lo.z + w);
  glm::vec3 d = glm::max(glm::max(lo - p, p - hi), glm::vec3(0.0f));
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

bool overlaps(const LodNode& n, const Box& bounds) {
  int w = n.width();
  return n.minX() < bounds.max.x && n.minX() + w > bounds.min.x && n.minZ() < bounds.max.z &&
         n.minZ() + w > bounds.min.z;
}

void refine(const LodNode& n, const Box& bounds, glm::vec3 camera, const LodSettings& s,
            std::vector<LodNode>& out) {
  if (!overlaps(n, bounds)) return;
  if (n.level == 0 || distanceToNode(n, bounds, camera) >= s.detailDistance * float(n.width())) {
    out.push_back(n);
    return;
  }
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) refine({n.level - 1, 2 * n.x + i, 2 * n.z + j}, bounds, camera, s, out);
}

}  // namespace

std::vector<LodNode> selectLodNodes(const Box& bounds, glm::vec3 camera, const LodSettings& s) {
  std::vector<LodNode> out;
  int w = kChunkEdge << s.coarsestLevel;
  int x0 = floorDiv(bounds.min.x, w), x1 = floorDiv(bounds.max.x - 1, w);
  int z0 = floorDiv(bounds.min.z, w), z1 = floorDiv(bounds.max.z - 1, w);
  for (int z = z0; z <= z1; ++z)
    for (int x = x0; x <= x1; ++x) refine({s.coarsestLevel, x, z}, bounds, camera, s, out);
  return out;
}

}  // namespace oe
