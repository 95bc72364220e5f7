#pragma once
// Factories of the built-in generators (one file each).
#include <memory>

#include "core/voxel/generators/Generator.h"

namespace oe {

std::unique_ptr<Generator> makeDefaultGenerator(uint32_t seed, const Box& bounds);
std::unique_ptr<Generator> makeFlatGenerator(uint32_t seed, const Box& bounds);
std::unique_ptr<Generator> makeHillsGenerator(uint32_t seed, const Box& bounds);
std::unique_ptr<Generator> makePlanetGenerator(uint32_t seed, const Box& bounds);

}  // namespace oe
