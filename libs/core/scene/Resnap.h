#pragma once
// Keeping placed models on the ground when it is sculpted: instances over a changed box move to
// the new surface in their vertical line (the one nearest their old height); those left with no
// ground within the edit's reach (dug out into a void, or sealed inside new rock) are removed.
#include "core/edit/BrushStroke.h"
#include "core/scene/SceneRefs.h"

namespace oe {

inline constexpr float kResnapTolerance = 1.5f;  // metres beyond the changed box searched for ground

// Re-snaps the instances standing in or at `changed`; records what it did in `delta`.
void resnapInstances(const World& world, InstanceSet& instances, const Catalog& catalog, const Box& changed,
                     InstanceDelta& delta);

struct SceneSculptResult {
  Box changed;                    // voxels written (empty if the stroke missed)
  size_t moved = 0, removed = 0;  // instances re-snapped / removed
};
// A terrain stroke with the re-snap of the instances on it, as one undo step.
Result<SceneSculptResult> sculptScene(SceneRefs scene, const BrushStroke& stroke,
                                      std::string label = "sculpt");

// Undo / redo of terrain and instances together; returns the voxel box written.
Box undoScene(SceneRefs scene);
Box redoScene(SceneRefs scene);

}  // namespace oe
