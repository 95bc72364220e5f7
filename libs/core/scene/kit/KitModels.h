#pragma once
// The kit's model families, one builder per generator (dispatched by NatureKit.cpp). Each fills
// parts and textures; NatureKit.cpp sets the name, leafCards and bounds.
#include <cstdint>

#include "core/scene/Model.h"

namespace oe::kit {

Model buildBroadleaf(uint32_t seed);
Model buildConifer(uint32_t seed);
Model buildBirch(uint32_t seed);
Model buildBush(uint32_t seed);
Model buildGrass(uint32_t seed);
Model buildFlowers(uint32_t seed);
Model buildRockBoulder(uint32_t seed);
Model buildRockSlab(uint32_t seed);
Model buildRockSpire(uint32_t seed);
Model buildFallenLog(uint32_t seed);
Model buildStag(uint32_t seed);

}  // namespace oe::kit
