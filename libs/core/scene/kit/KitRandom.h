#pragma once
// Deterministic randomness for the nature kit. Integer hashing only: <random>'s distributions are
// implementation-defined, and the same (generator, seed) must give the same model on every
// platform. Floats are made from the top 24 bits, so they are exact.
#include <cstdint>

namespace oe::kit {

inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Lattice hash for noise and per-texel randomness.
inline uint32_t hash3(int32_t x, int32_t y, int32_t z, uint32_t seed) {
  uint64_t h = splitmix64((uint64_t(uint32_t(x)) << 32) ^ uint32_t(y) ^ (uint64_t(seed) << 17));
  return uint32_t(splitmix64(h ^ uint32_t(z)) >> 32);
}

// [0, 1) from a hash.
inline float unitFromHash(uint32_t h) {
  return float(h >> 8) * (1.0f / 16777216.0f);
}

class KitRandom {
 public:
  explicit KitRandom(uint64_t seed, uint64_t stream = 0) : state_(splitmix64(seed ^ splitmix64(stream))) {}

  uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  float uniform() { return float(next() >> 40) * (1.0f / 16777216.0f); }  // [0, 1)
  float range(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  float symmetric(float amplitude) { return amplitude * (2.0f * uniform() - 1.0f); }
  int rangeInt(int lo, int hi) { return lo + int(next() % uint64_t(hi - lo + 1)); }  // inclusive
  bool chance(float p) { return uniform() < p; }
  // An independent stream, so that adding draws in one place does not shift everything after it.
  KitRandom fork(uint64_t salt) { return KitRandom(next(), salt); }

 private:
  uint64_t state_;
};

}  // namespace oe::kit
