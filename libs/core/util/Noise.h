#pragma once
// Seeded gradient noise (Perlin-style) in 2D and 3D, and fractal sums of it. Deterministic: the same
// seed and coordinates give the same value on every run and thread. Values lie roughly in [-1, 1].
#include <cstdint>

namespace oe::noise {

uint32_t hash(int32_t x, int32_t y, int32_t z, uint32_t seed);

float gradient2(float x, float y, uint32_t seed);
float gradient3(float x, float y, float z, uint32_t seed);

// Sum of `octaves` layers, each at twice the frequency and half the amplitude, normalized to [-1, 1].
float fbm2(float x, float y, uint32_t seed, int octaves);
float fbm3(float x, float y, float z, uint32_t seed, int octaves);
// Ridged fractal noise in [0, 1]: sharp crests where the base noise crosses zero.
float ridged2(float x, float y, uint32_t seed, int octaves);

}  // namespace oe::noise
