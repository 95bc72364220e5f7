// Checks every one of the 256 cube configurations against a brute-force classification written
// independently of the table builder.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/mesh/CubeTopology.h"
#include "core/mesh/MarchingCubesTables.h"

namespace oe {
namespace {

glm::vec3 corner(int c) { return {float(c & 1), float((c >> 1) & 1), float((c >> 2) & 1)}; }

// The 12 edges as corner pairs, found by brute force: corners differing in exactly one coordinate.
std::vector<std::pair<int, int>> edgesByBruteForce() {
  std::vector<std::pair<int, int>> e;
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b)
      if (glm::length(corner(a) - corner(b)) == 1.0f) e.push_back({a, b});
  return e;
}

TEST(MarchingCubesTables, TopologyIsConsistent) {
  auto edges = edgesByBruteForce();
  ASSERT_EQ(edges.size(), 12u);
  std::set<int> ids;
  for (auto [a, b] : edges) {
    int e = cube::edgeBetween(a, b);
    ids.insert(e);
    EXPECT_EQ(cube::edgeCorner0(e), a);
    EXPECT_EQ(cube::edgeCorner1(e), b);
  }
  EXPECT_EQ(ids.size(), 12u);
}

TEST(MarchingCubesTables, EveryCaseIsCompleteWatertightAndOriented) {
  auto edges = edgesByBruteForce();
  const auto& cases = marchingCubesCases();
  auto mid = [](int e) { return 0.5f * (corner(cube::edgeCorner0(e)) + corner(cube::edgeCorner1(e))); };
  for (int cs = 0; cs < 256; ++cs) {
    SCOPED_TRACE("case " + std::to_string(cs));
    auto solid = [cs](int c) { return ((cs >> c) & 1) != 0; };
    std::set<int> crossed;
    for (auto [a, b] : edges)
      if (solid(a) != solid(b)) crossed.insert(cube::edgeBetween(a, b));

    const McCase& c = cases[size_t(cs)];
    std::set<int> used;
    std::map<std::pair<int, int>, int> directed;
    for (int t = 0; t < c.triangleCount; ++t) {
      int e[3] = {c.edges[3 * t], c.edges[3 * t + 1], c.edges[3 * t + 2]};
      // Not degenerate: three different crossed edges.
      ASSERT_TRUE(e[0] != e[1] && e[1] != e[2] && e[0] != e[2]);
      for (int k = 0; k < 3; ++k) {
        ASSERT_TRUE(crossed.count(e[k])) << "triangle uses an edge that is not crossed";
        used.insert(e[k]);
        directed[{e[k], e[(k + 1) % 3]}]++;
      }
      // Oriented: the normal points from solid to air, i.e. against the gradient of the trilinear
      // interpolation of +1 (solid) and -1 (air) corner values, taken at the triangle's centre.
      glm::vec3 n = glm::cross(mid(e[1]) - mid(e[0]), mid(e[2]) - mid(e[0]));
      ASSERT_GT(glm::length(n), 1e-4f) << "triangle " << t << " has no area on edge midpoints";
      glm::vec3 p = (mid(e[0]) + mid(e[1]) + mid(e[2])) / 3.0f;
      glm::vec3 grad(0.0f);
      for (int k = 0; k < 8; ++k) {
        glm::vec3 q = corner(k);
        float v = solid(k) ? 1.0f : -1.0f;
        glm::vec3 w(q.x ? p.x : 1 - p.x, q.y ? p.y : 1 - p.y, q.z ? p.z : 1 - p.z);
        glm::vec3 s(q.x ? 1 : -1, q.y ? 1 : -1, q.z ? 1 : -1);
        grad += v * glm::vec3(s.x * w.y * w.z, w.x * s.y * w.z, w.x * w.y * s.z);
      }
      EXPECT_LT(glm::dot(n, grad), 0.0f) << "triangle " << t << " faces into the solid";
    }
    EXPECT_EQ(used, crossed) << "missing triangles: a crossed edge has no vertex in use";

    // Expected boundary segments on each cube face, by brute force: a face with two crossed edges
    // has one segment joining them; with four (diagonal solids) each solid corner is cut off.
    std::set<std::pair<int, int>> expected;
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        std::vector<int> fc;
        for (int k = 0; k < 8; ++k)
          if (((k >> axis) & 1) == side) fc.push_back(k);
        std::vector<int> fe;
        for (int i = 0; i < 4; ++i)
          for (int j = i + 1; j < 4; ++j)
            if (glm::length(corner(fc[size_t(i)]) - corner(fc[size_t(j)])) == 1.0f &&
                solid(fc[size_t(i)]) != solid(fc[size_t(j)]))
              fe.push_back(cube::edgeBetween(fc[size_t(i)], fc[size_t(j)]));
        if (fe.size() == 2) expected.insert(std::minmax(fe[0], fe[1]));
        if (fe.size() == 4) {
          for (int k : fc) {
            if (!solid(k)) continue;
            std::vector<int> around;
            for (int e : fe)
              if (cube::edgeCorner0(e) == k || cube::edgeCorner1(e) == k) around.push_back(e);
            ASSERT_EQ(around.size(), 2u);
            expected.insert(std::minmax(around[0], around[1]));
          }
        }
      }
    // Interior edges are shared by two triangles in opposite directions; edges used once lie on the
    // cube faces and are exactly the expected segments.
    std::set<std::pair<int, int>> boundary;
    for (auto [de, n] : directed) {
      EXPECT_EQ(n, 1) << "directed edge used twice: inconsistent orientation";
      bool reverse = directed.count({de.second, de.first}) > 0;
      if (!reverse) boundary.insert(std::minmax(de.first, de.second));
    }
    EXPECT_EQ(boundary, expected);
  }
}

TEST(MarchingCubesTables, EmptyAndFullCasesHaveNoTriangles) {
  EXPECT_EQ(marchingCubesCases()[0].triangleCount, 0);
  EXPECT_EQ(marchingCubesCases()[255].triangleCount, 0);
  EXPECT_EQ(marchingCubesCases()[1].triangleCount, 1);
}

}  // namespace
}  // namespace oe
