#pragma once
// Worm-like tunnels: where two 3D noise fields are both near zero, about 56 voxels between bends
// (the hills' caves, and those of the default preset's country beyond its middle).
#include <cstdint>

#include "core/voxel/Coords.h"
#include "core/voxel/Materials.h"

namespace oe {

// Carves voxel p's signed distance (voxels, positive = solid) and sets rock on the tunnel walls.
// radius: the tubes' radius in noise units (0.07 is about 7 voxels wide; 0 carves nothing).
// seed: the generator's; the tunnels follow seed + 101 and seed + 202.
void carveWormCaves(IVec3 p, float radius, uint32_t seed, float& dist, MaterialId& m);

}  // namespace oe
