#pragma once
// What scene edits work on: the terrain, the placed models, their catalog and the undo history.
#include "core/scene/Catalog.h"
#include "core/scene/InstanceSet.h"
#include "core/scene/UndoStack.h"
#include "core/voxel/World.h"

namespace oe {

struct SceneRefs {
  World& world;
  InstanceSet& instances;
  const Catalog& catalog;
  UndoStack& undo;
};

}  // namespace oe
