#include "core/voxel/lod/LodSelection.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include <glm/common.hpp>

namespace oe {

float distanceToNode(const LodNode& n, const Box& bounds, glm::vec3 p) {
  float w = float(n.width());
  glm::vec3 lo(float(n.minX()), float(bounds.min.y), float(n.minZ()));
  glm::vec3 hi(lo.x + w, float(bounds.max.y), lo.z + w);
  glm::vec3 d = glm::max(glm::max(lo - p, p - hi), glm::vec3(0.0f));
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

bool nodeContains(const LodNode& a, const LodNode& b) {
  if (a.level < b.level) return false;
  int shift = a.level - b.level;
  return floorDiv(b.x, 1 << shift) == a.x && floorDiv(b.z, 1 << shift) == a.z;
}

namespace {

bool overlaps(const LodNode& n, const Box& bounds) {
  int w = n.width();
  return n.minX() < bounds.max.x && n.minX() + w > bounds.min.x && n.minZ() < bounds.max.z &&
         n.minZ() + w > bounds.min.z;
}

void refine(const LodNode& n, const Box& bounds, glm::vec3 camera, const LodSettings& s,
            std::vector<LodNode>& out) {
  if (!overlaps(n, bounds)) return;
  float d = distanceToNode(n, bounds, camera);
  if (n.level == 0 || (d >= s.detailDistance * float(n.width()) && d >= s.fullDetailDistance)) {
    out.push_back(n);
    return;
  }
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) refine({n.level - 1, 2 * n.x + i, 2 * n.z + j}, bounds, camera, s, out);
}

// Splits leaves until no two touching leaves are more than one level apart (a restricted quadtree).
class Balancer {
 public:
  Balancer(const std::vector<LodNode>& leaves, const Box& bounds, int coarsest)
      : leaves_(leaves.begin(), leaves.end()), bounds_(bounds), coarsest_(coarsest) {}

  std::vector<LodNode> run() {
    std::vector<LodNode> todo(leaves_.begin(), leaves_.end());
    while (!todo.empty()) {
      LodNode n = todo.back();
      todo.pop_back();
      if (!leaves_.contains(n) || n.level == 0 || !touchesFinerThanOneBelow(n)) continue;
      leaves_.erase(n);
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
          LodNode c{n.level - 1, 2 * n.x + i, 2 * n.z + j};
          if (!overlaps(c, bounds_)) continue;
          leaves_.insert(c);
          todo.push_back(c);
        }
      // The split may now be too fine for the neighbours around it.
      for (int dz = -1; dz <= 1; ++dz)
        for (int dx = -1; dx <= 1; ++dx) coveringLeaf(n.level, n.x + dx, n.z + dz, todo);
    }
    return {leaves_.begin(), leaves_.end()};
  }

 private:
  // Pushes the leaf covering node (level, x, z) (itself or an ancestor), if any.
  void coveringLeaf(int level, int x, int z, std::vector<LodNode>& out) const {
    for (int a = level; a <= coarsest_; ++a) {
      LodNode n{a, x >> (a - level), z >> (a - level)};
      if (leaves_.contains(n)) return out.push_back(n);
    }
  }
  // Node (level, x, z) lies inside the bounds and is split into leaves finer than its level.
  bool subdivided(int level, int x, int z) const {
    LodNode n{level, x, z};
    if (!overlaps(n, bounds_)) return false;
    for (int a = level; a <= coarsest_; ++a)
      if (leaves_.contains(LodNode{a, x >> (a - level), z >> (a - level)})) return false;
    return true;
  }
  // A leaf finer than n.level - 1 touches n: some child of a neighbour, next to n, is split.
  bool touchesFinerThanOneBelow(const LodNode& n) const {
    const int l = n.level - 1, x0 = 2 * n.x, z0 = 2 * n.z;  // n's children span x0..x0+1, z0..z0+1
    for (int dz = -1; dz <= 2; ++dz)
      for (int dx = -1; dx <= 2; ++dx) {
        bool inside = dx >= 0 && dx <= 1 && dz >= 0 && dz <= 1;
        if (!inside && subdivided(l, x0 + dx, z0 + dz)) return true;
      }
    return false;
  }

  std::unordered_set<LodNode, LodNodeHash> leaves_;
  const Box& bounds_;
  int coarsest_;
};

}  // namespace

std::vector<LodNode> selectLodNodes(const Box& bounds, glm::vec3 camera, const LodSettings& s) {
  std::vector<LodNode> out;
  int w = kChunkEdge << s.coarsestLevel;
  int x0 = floorDiv(bounds.min.x, w), x1 = floorDiv(bounds.max.x - 1, w);
  int z0 = floorDiv(bounds.min.z, w), z1 = floorDiv(bounds.max.z - 1, w);
  for (int z = z0; z <= z1; ++z)
    for (int x = x0; x <= x1; ++x) refine({s.coarsestLevel, x, z}, bounds, camera, s, out);
  return Balancer(out, bounds, s.coarsestLevel).run();
}

}  // namespace oe
