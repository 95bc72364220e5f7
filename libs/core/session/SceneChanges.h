#pragma once
// What a SceneSession tells whoever shows the scene (the renderer, a test's recorder) about what
// changed since it last asked: remeshed terrain chunks and model types whose instances changed.
#include <cstdint>
#include <set>
#include <span>

#include "core/mesh/LodTerrain.h"
#include "core/mesh/TerrainMesh.h"
#include "core/scene/InstanceSet.h"
#include "core/scene/ModelLibrary.h"
#include "core/voxel/World.h"

namespace oe {

// What one publishChanges reported.
struct PublishedChanges {
  size_t chunks = 0;
  std::set<uint32_t> types;
};

class SceneChangeSink {
 public:
  virtual ~SceneChangeSink() = default;
  // The meshes of `chunks` in `mesh` are new (called only with at least one chunk).
  virtual void chunksChanged(const World& world, const TerrainMesh& mesh,
                             std::span<const ChunkCoord> chunks) = 0;
  // The instances of `types` changed (added, moved or removed); `library` loads their models.
  virtual void instancesChanged(const InstanceSet& instances, ModelLibrary& library,
                                const std::set<uint32_t>& types) = 0;
  // A streamed session's levels of detail made the meshes of update.added and dropped those of
  // update.removed (SceneSession::stream). Whoever draws only whole worlds may ignore it.
  virtual void levelsChanged(const LodTerrain& terrain, const LodTerrain::Update& update) {
    (void)terrain, (void)update;
  }
};

}  // namespace oe
