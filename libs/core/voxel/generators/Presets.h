#pragma once
// Factories of the built-in generators (one file each).
#include <memory>

#include <glm/vec3.hpp>

#include "core/voxel/generators/Generator.h"

namespace oe {

// version: 1 .. kGeneratorVersion (see DefaultGenerator.cpp and HillsGenerator.cpp for what changed).
std::unique_ptr<Generator> makeDefaultGenerator(uint32_t seed, const Box& bounds, int version);
std::unique_ptr<Generator> makeFlatGenerator(uint32_t seed, const Box& bounds);
std::unique_ptr<Generator> makeHillsGenerator(uint32_t seed, const Box& bounds, int version);
std::unique_ptr<Generator> makePlanetGenerator(uint32_t seed, const Box& bounds);

// Where the default preset puts its features, for furnishing the default scene (x, z on the
// ground plane; y a height near the ground there).
struct DefaultLandmarks {
  glm::vec3 meadow;      // centre of the flat meadow, at its level
  float meadowRadius;    // where it starts to rise
  glm::vec3 caveMouth;   // the tunnel's entrance at the foot of the cliff (its floor)
  glm::vec3 caveInward;  // unit, from the mouth into the plateau
  glm::vec3 chamber;     // from version 4: the middle of the chamber the cave leads into (at its floor)
  glm::vec3 plateau;     // the middle of the plateau above the cliff
  glm::vec3 valley;      // the valley floor between the meadow and the cliff
  float width;           // of the middle they lie in (from version 3 at most 256; before, the world's)
};
DefaultLandmarks defaultLandmarks(uint32_t seed, const Box& bounds, int version = kGeneratorVersion);

}  // namespace oe
