#include "core/scene/kit/KitNoise.h"

#include <cmath>

#include "core/scene/kit/KitRandom.h"

namespace oe::kit {
namespace {

inline float fade(float t) {
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}
inline float lerp(float a, float b, float t) {
  return a + (b - a) * t;
}
inline float lattice(int x, int y, int z, uint32_t seed) {
  return unitFromHash(hash3(x, y, z, seed)) * 2.0f - 1.0f;
}
inline int wrap(int i, int n) {
  return ((i % n) + n) % n;
}

}  // namespace

float valueNoise3(glm::vec3 p, uint32_t seed) {
  float fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
  int x = int(fx), y = int(fy), z = int(fz);
  float tx = fade(p.x - fx), ty = fade(p.y - fy), tz = fade(p.z - fz);
  float c[2][2];
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      c[dz][dy] = lerp(lattice(x, y + dy, z + dz, seed), lattice(x + 1, y + dy, z + dz, seed), tx);
  return lerp(lerp(c[0][0], c[0][1], ty), lerp(c[1][0], c[1][1], ty), tz);
}

float fbm3(glm::vec3 p, uint32_t seed, int octaves) {
  float sum = 0.0f, amp = 1.0f, norm = 0.0f;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * valueNoise3(p, seed + uint32_t(o) * 7919u);
    norm += amp;
    amp *= 0.5f;
    p *= 2.0f;
  }
  return sum / norm;
}

float periodicNoise2(float x, float y, int periodX, int periodY, uint32_t seed) {
  float fx = std::floor(x), fy = std::floor(y);
  int ix = int(fx), iy = int(fy);
  float tx = fade(x - fx), ty = fade(y - fy);
  int x0 = wrap(ix, periodX), x1 = wrap(ix + 1, periodX), y0 = wrap(iy, periodY), y1 = wrap(iy + 1, periodY);
  float a = lerp(lattice(x0, y0, 0, seed), lattice(x1, y0, 0, seed), tx);
  float b = lerp(lattice(x0, y1, 0, seed), lattice(x1, y1, 0, seed), tx);
  return lerp(a, b, ty);
}

float periodicFbm2(float x, float y, int periodX, int periodY, uint32_t seed, int octaves) {
  float sum = 0.0f, amp = 1.0f, norm = 0.0f;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * periodicNoise2(x, y, periodX, periodY, seed + uint32_t(o) * 7919u);
    norm += amp;
    amp *= 0.5f;
    x *= 2.0f, y *= 2.0f, periodX *= 2, periodY *= 2;
  }
  return sum / norm;
}

}  // namespace oe::kit
