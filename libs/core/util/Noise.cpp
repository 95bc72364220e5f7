#include "core/util/Noise.h"

#include <cmath>

namespace oe::noise {
namespace {

inline float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }
inline float lerp(float a, float b, float t) { return a + (b - a) * t; }

inline float grad2(uint32_t h, float x, float y) {
  // Eight directions: axes and diagonals.
  switch (h & 7) {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return 1.41421356f * x;
    case 5: return -1.41421356f * x;
    case 6: return 1.41421356f * y;
    default: return -1.41421356f * y;
  }
}

inline float grad3(uint32_t h, float x, float y, float z) {
  // The twelve cube edge directions (and four repeats), as in improved Perlin noise.
  switch (h & 15) {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return x + z;
    case 5: return -x + z;
    case 6: return x - z;
    case 7: return -x - z;
    case 8: return y + z;
    case 9: return -y + z;
    case 10: return y - z;
    case 11: return -y - z;
    case 12: return x + y;
    case 13: return -x + y;
    case 14: return -y + z;
    default: return -y - z;
  }
}

}  // namespace

uint32_t hash(int32_t x, int32_t y, int32_t z, uint32_t seed) {
  uint32_t h = seed * 0x9E3779B9u;
  h ^= uint32_t(x) * 0x85EBCA6Bu;
  h = (h << 13) | (h >> 19);
  h ^= uint32_t(y) * 0xC2B2AE35u;
  h = (h << 13) | (h >> 19);
  h ^= uint32_t(z) * 0x27D4EB2Fu;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  h *= 0x846CA68Bu;
  h ^= h >> 16;
  return h;
}

float gradient2(float x, float y, uint32_t seed) {
  float fx = std::floor(x), fy = std::floor(y);
  int ix = int(fx), iy = int(fy);
  float rx = x - fx, ry = y - fy;
  float u = fade(rx), v = fade(ry);
  float n00 = grad2(hash(ix, iy, 0, seed), rx, ry);
  float n10 = grad2(hash(ix + 1, iy, 0, seed), rx - 1, ry);
  float n01 = grad2(hash(ix, iy + 1, 0, seed), rx, ry - 1);
  float n11 = grad2(hash(ix + 1, iy + 1, 0, seed), rx - 1, ry - 1);
  return 0.7071f * lerp(lerp(n00, n10, u), lerp(n01, n11, u), v) * 1.41421356f;
}

float gradient3(float x, float y, float z, uint32_t seed) {
  float fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  int ix = int(fx), iy = int(fy), iz = int(fz);
  float rx = x - fx, ry = y - fy, rz = z - fz;
  float u = fade(rx), v = fade(ry), w = fade(rz);
  auto g = [&](int dx, int dy, int dz) {
    return grad3(hash(ix + dx, iy + dy, iz + dz, seed), rx - float(dx), ry - float(dy), rz - float(dz));
  };
  float x00 = lerp(g(0, 0, 0), g(1, 0, 0), u), x10 = lerp(g(0, 1, 0), g(1, 1, 0), u);
  float x01 = lerp(g(0, 0, 1), g(1, 0, 1), u), x11 = lerp(g(0, 1, 1), g(1, 1, 1), u);
  return lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

float fbm2(float x, float y, uint32_t seed, int octaves) {
  float sum = 0, amp = 1, norm = 0;
  for (int i = 0; i < octaves; ++i) {
    sum += amp * gradient2(x, y, seed + uint32_t(i) * 1013u);
    norm += amp;
    amp *= 0.5f;
    x = x * 2.0f + 17.3f;
    y = y * 2.0f - 9.1f;
  }
  return sum / norm;
}

float fbm3(float x, float y, float z, uint32_t seed, int octaves) {
  float sum = 0, amp = 1, norm = 0;
  for (int i = 0; i < octaves; ++i) {
    sum += amp * gradient3(x, y, z, seed + uint32_t(i) * 1013u);
    norm += amp;
    amp *= 0.5f;
    x = x * 2.0f + 17.3f;
    y = y * 2.0f - 9.1f;
    z = z * 2.0f + 3.7f;
  }
  return sum / norm;
}

float ridged2(float x, float y, uint32_t seed, int octaves) {
  float sum = 0, amp = 1, norm = 0;
  for (int i = 0; i < octaves; ++i) {
    float n = 1.0f - std::fabs(gradient2(x, y, seed + uint32_t(i) * 7919u));
    sum += amp * n * n;
    norm += amp;
    amp *= 0.5f;
    x = x * 2.0f + 5.2f;
    y = y * 2.0f + 1.3f;
  }
  return sum / norm;
}

}  // namespace oe::noise
