#pragma once
// Value noise for the nature kit (shapes and textures): lattice values from an integer hash,
// quintic interpolation, so it is the same everywhere. Values lie in [-1, 1].
#include <cstdint>

#include <glm/vec3.hpp>

namespace oe::kit {

float valueNoise3(glm::vec3 p, uint32_t seed);
// Sum of octaves, each twice the frequency and half the amplitude, normalised to [-1, 1].
float fbm3(glm::vec3 p, uint32_t seed, int octaves);

// Tileable 2D noise: the lattice wraps every (periodX, periodY) cells, so a texture sampled over
// one period repeats without a seam. Each fbm octave doubles the periods.
float periodicNoise2(float x, float y, int periodX, int periodY, uint32_t seed);
float periodicFbm2(float x, float y, int periodX, int periodY, uint32_t seed, int octaves);

}  // namespace oe::kit
