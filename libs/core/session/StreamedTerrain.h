#pragma once
// The terrain of a world too large to generate whole (more than kMaxWholeWorldVoxels). The world
// holds its edited chunks, and those an edit or a ground probe needed lately (made again by the
// generator, at most a budget of them: the oldest unedited ones go first). What is drawn and
// picked is the levels of detail (mesh/LodTerrain), streamed nearest first in time slices.
#include <deque>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/mesh/LodTerrain.h"
#include "core/pick/Camera.h"
#include "core/pick/TerrainPick.h"
#include "core/voxel/World.h"
#include "core/voxel/generators/Generator.h"
#include "core/voxel/lod/LevelSource.h"

namespace oe {

// How a session's terrain is shown in levels of detail: from where, what the view sees, and how
// long one call may spend making meshes.
struct StreamView {
  glm::vec3 eye{0.0f};
  LodTerrain::BoxFilter visible;
  double budgetMs = 20.0;
  bool outOfView = true;  // make what is out of view too, after the rest: the view may turn
  // Make the meshes on a worker thread (LodTerrain::updateInBackground; budgetMs unused): the
  // call returns at once, with what the last batch made.
  bool background = false;
};

class StreamedTerrain {
 public:
  // world: loaded with WorldLoad::EditedOnly (or new), generatedBy set; it and generator outlive
  // this. residentBudgetBytes: the most memory the unedited chunks made for edits may take.
  StreamedTerrain(World& world, const Generator& generator, size_t residentBudgetBytes, LodSettings lod = {});
  StreamedTerrain(const StreamedTerrain&) = delete;  // the levels refer to source_
  StreamedTerrain& operator=(const StreamedTerrain&) = delete;

  // Makes every chunk of the columns meeting box resident: the generator's voxels where the world
  // holds none. Evicts the least recently used unedited chunks outside box beyond the budget.
  void makeResident(const Box& voxelBox);
  bool isResident(ChunkCoord c) const;
  size_t residentCount() const { return order_.size(); }
  static constexpr size_t kDefaultResidentBudget = size_t(512) << 20;

  // After edits: the levels' meshes over the world's dirty chunks are remade (dirty flags cleared).
  void takeEdits();
  LodTerrain::Update stream(const StreamView& view);
  // Waits for meshes being made in the background: before anything writes the world's voxels.
  void settle() { lod_->waitForBackground(); }
  // The levels of detail are made with these settings from now on; the meshes made go (levels()
  // is a new terrain), the resident chunks stay.
  void setLodSettings(const LodSettings& settings) {
    settle();
    lod_ = std::make_unique<LodTerrain>(source_, settings);
  }
  const LodTerrain& levels() const { return *lod_; }
  const Generator& generator() const { return generator_; }
  size_t pending() const { return lod_->pendingCount(); }
  size_t pendingInView() const { return lod_->pendingInViewCount(); }
  // The last view streamed is drawn whole and up to date (false before the first, and while an
  // edit is not drawn yet).
  bool complete() const {
    return streamed_ && pending() == 0 && lod_->staleCount() == 0 && world_.dirtyStamp() == seenDirty_;
  }
  // Complete, and refined as far as a still camera gets (LodTerrain's resting): a window may stop
  // streaming a still view.
  bool settled() const { return complete() && !lod_->awaitsRest(); }

  // The first drawn triangle facing the ray (level in the hit: which level drew it).
  std::optional<TerrainHit> pick(const Ray& ray, float maxDistance) const;
  // A hit on a coarse level moved onto the full-detail surface: the field's first crossing along
  // the ray near the hit (the chunks there made resident). nullopt: none found there.
  std::optional<TerrainHit> refine(const TerrainHit& hit, const Ray& ray);
  // The first crossing into the solid along the ray on the full-detail field, making the columns
  // it passes resident: for a ray where nothing is drawn yet (the command line's picks).
  std::optional<TerrainHit> march(const Ray& ray, float maxDistance);

 private:
  void evictBeyondBudget(const Box& keepChunks);
  float densityAt(glm::vec3 p) const;
  std::optional<TerrainHit> firstCrossing(const Ray& ray, float t0, float t1, float step);
  std::optional<TerrainHit> search(const Ray& ray, float t0, float t1, float step);

  World& world_;
  const Generator& generator_;
  size_t budgetChunks_;
  LevelSource source_;
  std::unique_ptr<LodTerrain> lod_;
  std::vector<uint8_t> resident_;  // per world chunk: 1 made here, 2 edited (never evicted)
  std::vector<uint32_t> lastUse_;  // per world chunk: the clock when last made resident or used
  struct Queued {
    ChunkCoord c;
    uint32_t stamp;  // lastUse_ when queued
  };
  std::deque<Queued> order_;  // chunks made here, least recently used first
  uint32_t clock_ = 0;
  struct Bounds {
    glm::vec3 lo, hi;
  };
  std::unordered_map<LodNode, Bounds, LodNodeHash> bounds_;  // of each drawn mesh
  bool streamed_ = false;
  uint64_t seenDirty_ = ~uint64_t(0);  // the world's dirtyStamp when edits were last taken
};

}  // namespace oe
