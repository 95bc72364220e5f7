#pragma once
// What the logic tells whatever draws the scene: the window's renderer implements it. The logic
// only reports what changed; uploading, thumbnails and screenshots stay with the drawing side.
#include <set>
#include <vector>

#include "core/mesh/TerrainMesh.h"
#include "core/scene/InstanceSet.h"
#include "core/scene/ModelLibrary.h"

namespace oe::editor {

class SceneView {
 public:
  virtual ~SceneView() = default;
  // Another document replaced the one drawn: drop everything of the old one.
  virtual void sceneReplaced() = 0;
  virtual void chunksChanged(const World& world, const TerrainMesh& mesh,
                             const std::vector<ChunkCoord>& chunks) = 0;
  virtual void instancesChanged(const InstanceSet& instances, ModelLibrary& library,
                                const std::set<uint32_t>& types) = 0;
  // A model type was added: its palette picture is missing.
  virtual void catalogChanged() = 0;
};

}  // namespace oe::editor
