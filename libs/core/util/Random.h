#pragma once
// A small deterministic random generator (SplitMix64): the same seed gives the same sequence on
// every platform, unlike the std distributions, so scattered scenes are reproducible.
#include <cstdint>

namespace oe {

class Random {
 public:
  explicit Random(uint64_t seed) : s_(seed) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1).
  float uniform() { return float(next() >> 40) * (1.0f / 16777216.0f); }
  float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  uint32_t next32() { return uint32_t(next() >> 32); }

 private:
  uint64_t s_;
};

}  // namespace oe
