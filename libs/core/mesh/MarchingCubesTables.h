#pragma once
// Marching Cubes triangle table, built by code from the cube topology (see the .cpp for the rule).
#include <array>
#include <cstdint>

namespace oe {

inline constexpr int kMcMaxTriangles = 5;

struct McCase {
  uint8_t triangleCount = 0;
  // Edge ids (see CubeTopology.h), three per triangle, counter-clockwise seen from the air side.
  std::array<uint8_t, 3 * kMcMaxTriangles> edges{};
};

// Indexed by the case number: bit c set when corner c is solid (density > iso value).
const std::array<McCase, 256>& marchingCubesCases();

}  // namespace oe
