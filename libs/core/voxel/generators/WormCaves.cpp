#include "core/voxel/generators/WormCaves.h"

#include <cmath>

#include "core/util/Noise.h"

namespace oe {

void carveWormCaves(IVec3 p, float radius, uint32_t seed, float& dist, MaterialId& m) {
  constexpr float kScale = 56.0f;
  float x = float(p.x) / kScale, y = float(p.y) / (0.6f * kScale), z = float(p.z) / kScale;
  float a = noise::gradient3(x, y, z, seed + 101u);
  if (std::fabs(a) > 0.12f) return;  // cheap reject: far from both zero sheets
  float b = noise::gradient3(x + 31.4f, y, z - 12.7f, seed + 202u);
  float tube = std::sqrt(a * a + b * b);
  float caveDist = (radius - tube) * kScale * 0.9f;  // approximate distance to the tube wall, voxels
  if (caveDist > -2.0f && m != id(Material::Sand)) m = id(Material::Rock);  // cave walls
  dist = std::min(dist, -caveDist);
}

}  // namespace oe
