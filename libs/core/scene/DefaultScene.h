#pragma once
// The built-in default scene, the first thing a newcomer sees: a 4 km world of the default preset
// (mountains, valleys, cliffs, a lake bed and caves around a hand-made middle: the meadow, the
// valley and its lake bed, the cliff with its overhang and walk-in cave) furnished to show what
// the editor places: a forest on the plateau, trees on the slopes around the meadow, grass and
// flowers in it, bushes and boulders in the valley, fallen logs, and a stag at the cave mouth.
#include "core/scene/Scene.h"
#include "core/util/Result.h"

namespace oe {

inline constexpr IVec3 kDefaultSceneSize{4096, 256, 4096};
inline constexpr uint32_t kDefaultSceneSeed = 1;

// The default scene: its world too large to hold whole, so it holds no voxels (the generator makes
// them where they are needed: a streamed session), its models, and camera bookmarks: "start"
// (where the editor and `render` begin), and F5 to F7 (the middle, the cave, the far country).
Result<Scene> makeDefaultScene();

// Adds the models to a scene whose terrain is the default preset for seed, with the chunks of the
// middle (defaultLandmarks) in its world (not undoable: it is where the scene starts).
// Deterministic.
Status furnishDefaultScene(Scene& scene, uint32_t seed);

}  // namespace oe
