#pragma once
// A fast, stable 64-bit content hash (not cryptographic). Same bytes in, same value out, on
// every platform of the same endianness.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include <glm/vec3.hpp>

namespace oe {

class Hasher {
 public:
  void addBytes(const void* data, size_t n) {
    const auto* p = static_cast<const uint8_t*>(data);
    while (n >= 8) {
      uint64_t w;
      std::memcpy(&w, p, 8);
      mix(w);
      p += 8;
      n -= 8;
    }
    uint64_t tail = 0;
    std::memcpy(&tail, p, n);
    mix(tail ^ (uint64_t(n) << 56));
  }
  void add(uint64_t v) { mix(v); }
  void add(glm::ivec3 v) {
    mix(uint64_t(uint32_t(v.x)) | (uint64_t(uint32_t(v.y)) << 32));
    mix(uint32_t(v.z));
  }
  uint64_t value() const {
    uint64_t x = h_;
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdull;
    x ^= x >> 33;
    x *= 0xc4ceb9fe1a85ec53ull;
    return x ^ (x >> 33);
  }

 private:
  void mix(uint64_t w) {
    h_ ^= w * 0x9E3779B97F4A7C15ull;
    h_ = ((h_ << 29) | (h_ >> 35)) * 0xBF58476D1CE4E5B9ull;
  }
  uint64_t h_ = 0x6A09E667F3BCC909ull;
};

}  // namespace oe
