#pragma once
// The built-in default scene, the first thing a newcomer sees: the default preset's terrain (the
// meadow, the valley and lake bed, the cliff with its overhang and cave) furnished to show what
// the editor places: a forest on the plateau, trees on the slopes around the meadow, grass and
// flowers in it, bushes and boulders in the valley, fallen logs, and a stag at the cave mouth.
#include "core/scene/Scene.h"

namespace oe {

inline constexpr IVec3 kDefaultSceneSize{256, 128, 256};
inline constexpr uint32_t kDefaultSceneSeed = 1;

// Adds the models to a scene whose terrain is the default preset for seed (not undoable: it is
// where the scene starts). Deterministic.
Status furnishDefaultScene(Scene& scene, uint32_t seed);

}  // namespace oe
