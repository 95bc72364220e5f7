#pragma once
// A check that this build makes the same terrain as the one that saved a scene. A file of
// Unlisted::Generated holds only edited chunks, so the rest must come out of the generator bit for
// bit; math libraries (sin, exp) may round differently on other systems. The probe hashes what the
// generator makes for a few chunk columns spread over the world, and a file whose probe this
// build does not reproduce is refused instead of opening with other terrain. Internal to io.
#include <cstdint>

#include "core/voxel/World.h"

namespace oe {
class Generator;
}

namespace oe::scenefile {

int64_t generatorProbe(const Box& worldBounds, const Generator& generator);

}  // namespace oe::scenefile
