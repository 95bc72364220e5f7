#include "core/mesh/MarchingCubesTables.h"

#include <algorithm>
#include <cassert>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/mesh/CubeTopology.h"

// The table is derived, not copied: on every cube face, segments join the crossed face edges so that
// the solid corners lie on their left (seen from outside); on a face with two diagonal solid corners
// the solid corners are kept apart. The rule depends only on a face's four corners, so two cells
// sharing a face always agree and the surface is watertight. Each crossed cube edge starts a segment
// on one of its faces and ends one on the other, so the segments chain into closed loops, and each
// loop is triangulated as a fan.

namespace oe {
namespace {

glm::vec3 cornerPos(int c) { return {float(c & 1), float((c >> 1) & 1), float((c >> 2) & 1)}; }
glm::vec3 mid(int e) { return 0.5f * (cornerPos(cube::edgeCorner0(e)) + cornerPos(cube::edgeCorner1(e))); }

// The four corners of face (axis a, side s) in counter-clockwise order seen from outside the cube.
std::array<int, 4> faceCorners(int a, int s) {
  int u = (a + 1) % 3, v = (a + 2) % 3;  // (u, v, a) is right-handed
  const int uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::array<int, 4> out{};
  for (int i = 0; i < 4; ++i) {
    int j = s == 1 ? i : (4 - i) % 4;
    out[i] = (s << a) | (uv[j][0] << u) | (uv[j][1] << v);
  }
  return out;
}

std::array<McCase, 256> buildCases() {
  std::array<McCase, 256> cases{};
  bool flip = false;
  for (int pass = 0; pass < 2; ++pass) {
    for (int cs = 0; cs < 256; ++cs) {
      auto solid = [cs](int c) { return (cs >> c) & 1; };
      int succ[12];
      for (int& s : succ) s = -1;
      for (int a = 0; a < 3; ++a)
        for (int s = 0; s < 2; ++s) {
          auto cc = faceCorners(a, s);
          for (int i = 0; i < 4; ++i) {
            if (!solid(cc[i]) || solid(cc[(i + 1) % 4])) continue;
            int m = i;
            while (solid(cc[m])) m = (m + 3) % 4;
            succ[cube::edgeBetween(cc[i], cc[(i + 1) % 4])] = cube::edgeBetween(cc[m], cc[(m + 1) % 4]);
          }
        }
      McCase& out = cases[cs];
      out.triangleCount = 0;
      bool seen[12] = {};
      for (int e0 = 0; e0 < 12; ++e0) {
        if (succ[e0] < 0 || seen[e0]) continue;
        int loop[12], n = 0;
        for (int e = e0; !seen[e]; e = succ[e]) {
          seen[e] = true;
          loop[n++] = e;
        }
        // Fan from the loop vertex that keeps the thinnest triangle widest (measured on edge
        // midpoints), so no triangle is degenerate for the typical surface.
        int best = 0;
        float bestScore = -1.0f;
        for (int s0 = 0; s0 < n; ++s0) {
          float score = 1e9f;
          for (int k = 1; k + 1 < n; ++k) {
            glm::vec3 a = mid(loop[s0]), b = mid(loop[(s0 + k) % n]), c = mid(loop[(s0 + k + 1) % n]);
            score = std::min(score, glm::length(glm::cross(b - a, c - a)));
          }
          if (score > bestScore + 1e-6f) best = s0, bestScore = score;
        }
        for (int k = 1; k + 1 < n; ++k) {
          assert(out.triangleCount < kMcMaxTriangles);
          uint8_t* t = &out.edges[3 * out.triangleCount++];
          int i1 = (best + k) % n, i2 = (best + k + 1) % n;
          t[0] = uint8_t(loop[best]);
          t[1] = uint8_t(loop[flip ? i2 : i1]);
          t[2] = uint8_t(loop[flip ? i1 : i2]);
        }
      }
    }
    if (pass == 1) break;
    // Choose the winding once, from the case with only corner 0 solid: its normal must point away
    // from corner 0.
    const McCase& c1 = cases[1];
    glm::vec3 n = glm::cross(mid(c1.edges[1]) - mid(c1.edges[0]), mid(c1.edges[2]) - mid(c1.edges[0]));
    flip = glm::dot(n, glm::vec3(1.0f)) < 0.0f;
  }
  return cases;
}

}  // namespace

const std::array<McCase, 256>& marchingCubesCases() {
  static const std::array<McCase, 256> cases = buildCases();
  return cases;
}

}  // namespace oe
