#include "core/mesh/BlockField.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace oe {

BlockField::BlockField(const MarchingCubes::Block& block, ChunkCoord c, int level)
    : block_(block), origin_(glm::vec3(c.origin()) * float(1 << level)), step_(float(1 << level)) {}

float BlockField::sample(int x, int y, int z) const {
  // Arithmetic shifts: -1 >> kChunkShift is -1, the chunk before the middle one.
  int cx = (x >> kChunkShift) + 1, cy = (y >> kChunkShift) + 1, cz = (z >> kChunkShift) + 1;
  if (cx < 0 || cx > 2 || cy < 0 || cy > 2 || cz < 0 || cz > 2) return float(kDensityAir);
  const Chunk* ch = block_[cz][cy][cx];
  if (!ch) return float(kDensityAir);
  if (ch->isUniform()) return float(ch->uniformValue().density);
  return float(ch->densities()[localIndex(x & kChunkMask, y & kChunkMask, z & kChunkMask)]);
}

float BlockField::density(glm::vec3 p) const {
  glm::vec3 s = (p - origin_) / step_;
  glm::vec3 f = glm::floor(s);
  glm::vec3 t = s - f;
  int x = int(f.x), y = int(f.y), z = int(f.z);
  float v[2][2];
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy) {
      float a = sample(x, y + dy, z + dz), b = sample(x + 1, y + dy, z + dz);
      v[dz][dy] = a + (b - a) * t.x;
    }
  float lo = v[0][0] + (v[0][1] - v[0][0]) * t.y, hi = v[1][0] + (v[1][1] - v[1][0]) * t.y;
  return lo + (hi - lo) * t.z;
}

float BlockField::solidReach(glm::vec3 p, glm::vec3 dir, float length) const {
  constexpr int kSteps = 4;
  float prevT = 0.0f, prev = std::max(density(p), 0.0f);  // p lies on the surface
  for (int k = 1; k <= kSteps; ++k) {
    float t = length * float(k) / float(kSteps);
    float d = density(p + dir * t);
    if (d < 0.0f) {
      float zero = prevT + (t - prevT) * prev / (prev - d);
      return 0.75f * zero;
    }
    prevT = t, prev = d;
  }
  return length;
}

}  // namespace oe
