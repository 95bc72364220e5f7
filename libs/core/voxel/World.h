#pragma once
// The voxel world: a chunk-aligned box of chunks stored densely by chunk coordinate.
// Voxels outside the box read as air and writes outside it are clipped (ignored).
#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/voxel/Chunk.h"
#include "core/voxel/Coords.h"

namespace oe {

// A mesher's surface reads at most this many voxels beyond a chunk on each side (its apron).
inline constexpr int kMaxMeshPadding = 2;
// A mesh's ambient occlusion reads the solid share of the voxels up to this far beyond its chunk
// (AmbientOcclusion).
inline constexpr int kOcclusionReach = 16;
// How far beyond its chunk a chunk's mesh depends on the voxels: writes mark the chunks within
// this distance dirty (World::markDirty).
inline constexpr int kMeshReach = kOcclusionReach > kMaxMeshPadding ? kOcclusionReach : kMaxMeshPadding;

// Largest world box accepted: x and z at most 16384 voxels, y at most 4096, and at most 2^38
// voxels in all (16384 x 1024 x 16384). A World of it holds one small slot per chunk (about
// 160 MB at the largest); its voxels are made where they are needed.
inline constexpr int kMaxWorldWidth = 16384, kMaxWorldHeight = 4096;
inline constexpr int64_t kMaxWorldVoxels = int64_t(1) << 38;
// Largest world that may be generated and held whole (about 2 GiB when every chunk is dense): what
// the editor, apply, info, export and a full-detail render need today. Larger worlds are written
// by `new` and drawn by levels of detail (`render --lod`), which read only their edited chunks.
inline constexpr int64_t kMaxWholeWorldVoxels = int64_t(1) << 30;

class World {
 public:
  // bounds: non-empty, chunk-aligned, at most kMaxWorldVoxels (asserted; validate user input with
  // validateWorldBounds first).
  explicit World(const Box& bounds);

  const Box& bounds() const { return bounds_; }
  // Chunk coordinates covered, as a half-open box.
  const Box& chunkBox() const { return chunkBox_; }
  size_t chunkCount() const { return chunks_.size(); }

  bool containsChunk(ChunkCoord c) const { return chunkBox_.contains({c.x, c.y, c.z}); }
  Chunk* chunk(ChunkCoord c) { return containsChunk(c) ? &chunks_[slot(c)] : nullptr; }
  const Chunk* chunk(ChunkCoord c) const { return containsChunk(c) ? &chunks_[slot(c)] : nullptr; }
  // Chunks are numbered 0..chunkCount()-1, x fastest; chunkIndex(c) requires containsChunk(c).
  size_t chunkIndex(ChunkCoord c) const { return slot(c); }
  ChunkCoord chunkAt(size_t index) const;

  Voxel get(IVec3 p) const;
  // Returns false (and writes nothing) outside the bounds. Marks affected chunks dirty.
  bool set(IVec3 p, Voxel v);

  // Copy a box of voxels (x fastest) out of / into the world. Reads outside the bounds give air;
  // writes outside are clipped. out/in hold box.volume() elements. writeVoxels compacts the chunks
  // it wrote that became uniform.
  void readDensities(const Box& box, int8_t* out) const;
  void readMaterials(const Box& box, MaterialId* out) const;
  void readVoxels(const Box& box, Voxel* out) const;
  void writeVoxels(const Box& box, const Voxel* in);

  // Dirty chunks need remeshing. markDirty marks every chunk whose mesh reads voxels of box (its
  // own, its apron's, its occlusion's: kMeshReach).
  void markDirty(const Box& voxelBox);
  void markAllDirty();
  void clearAllDirty() {
    std::fill(dirty_.begin(), dirty_.end(), 0);
    dirtyCount_ = 0;
    dirtyBoxes_.clear();
  }
  // The voxels written since c was last cleared that made it dirty (the union of their boxes, so
  // possibly beyond c: its apron), or c's own box where that is not known (markAllDirty). Lets a
  // reader whose meshes are larger than a chunk remake only those the writes reach.
  Box dirtyBox(ChunkCoord c) const;
  // Changes whenever chunks are marked dirty: a reader that saw it unchanged need not scan them.
  uint64_t dirtyStamp() const { return dirtyStamp_; }
  bool isDirty(ChunkCoord c) const { return containsChunk(c) && dirty_[slot(c)]; }
  void clearDirty(ChunkCoord c);
  std::vector<ChunkCoord> dirtyChunks() const;

  // Unsaved chunks: their voxels changed since the scene file last stored them. Writes through
  // set/writeVoxels mark them; a new or generated world has every chunk unsaved.
  bool isUnsaved(ChunkCoord c) const { return containsChunk(c) && unsaved_[slot(c)]; }
  std::vector<ChunkCoord> unsavedChunks() const;
  void markAllUnsaved() { std::fill(unsaved_.begin(), unsaved_.end(), 1); }
  void clearUnsaved() { std::fill(unsaved_.begin(), unsaved_.end(), 0); }

  // Edited chunks may differ from what the world's generator makes for them; the scene file stores
  // only those when the world came from a known generator (generatedBy). Every write marks its
  // chunks edited, and so does construction: a chunk is unedited only once a generator made it
  // (or, for writeNewScene, will make it). The flags mean something only with a non-empty
  // generatedBy matching the scene's settings; the scene file checks that before relying on them.
  bool isEdited(ChunkCoord c) const { return containsChunk(c) && edited_[slot(c)]; }
  void markEdited(ChunkCoord c) {
    if (!containsChunk(c)) return;
    edited_[slot(c)] = 1;
    editedBoxes_.erase(slot(c));  // all of it
  }
  void markGenerated(ChunkCoord c) {
    if (!containsChunk(c)) return;
    edited_[slot(c)] = 0;
    editedBoxes_.erase(slot(c));
  }
  // The part of an edited chunk its writes reached since a generator made it (the voxels beyond
  // are still the generator's), or all of it where that is not known (marked edited, loaded, never
  // generated). Empty for an unedited chunk. Lets coarse levels of detail keep the generator's
  // samples wherever the voxels are its own.
  Box editedBox(ChunkCoord c) const;
  size_t editedChunkCount() const { return size_t(std::count(edited_.begin(), edited_.end(), uint8_t(1))); }
  // The generator that made the unedited chunks ("preset" and seed), empty if none did.
  struct Origin {
    std::string preset;
    uint32_t seed = 0;
    int version = 0;  // of the presets' output (kGeneratorVersion when made by this build)
    friend bool operator==(const Origin&, const Origin&) = default;
  };
  const Origin& generatedBy() const { return origin_; }
  void setGeneratedBy(Origin o) { origin_ = std::move(o); }

  // Compacts every dense chunk that is uniform. Returns how many were compacted.
  size_t compactAll();

  // A hash of the logical voxel content and bounds: equal for worlds with equal voxels, whatever
  // their chunks' storage (dense or uniform).
  uint64_t contentHash() const;

  struct Stats {
    size_t chunks = 0, uniformChunks = 0, denseChunks = 0, memoryBytes = 0;
  };
  Stats stats() const;

 private:
  void noteWritten(ChunkCoord c, const Box& part);  // part: the voxels written, within c
  size_t slot(ChunkCoord c) const {
    return size_t(c.x - chunkBox_.min.x) +
           size_t(chunkBox_.max.x - chunkBox_.min.x) *
               (size_t(c.y - chunkBox_.min.y) +
                size_t(chunkBox_.max.y - chunkBox_.min.y) * size_t(c.z - chunkBox_.min.z));
  }

  Box bounds_;
  Box chunkBox_;
  std::vector<Chunk> chunks_;
  std::vector<uint8_t> dirty_;
  std::unordered_map<size_t, Box> dirtyBoxes_;  // by slot, of dirty chunks whose writes are known
  size_t dirtyCount_ = 0;                       // of dirty_ set
  std::vector<uint8_t> unsaved_;
  std::vector<uint8_t> edited_;
  std::unordered_map<size_t, Box> editedBoxes_;  // by slot, of edited chunks made by a generator
  Origin origin_;
  uint64_t dirtyStamp_ = 0;
};

// Checks user-supplied world bounds; returns an empty string if valid, else the reason.
const char* validateWorldBounds(const Box& bounds);
// The same, and at most kMaxWholeWorldVoxels (else kTooLargeToHoldWhole): for the operations
// that generate every chunk.
const char* validateWholeWorld(const Box& bounds);
inline constexpr const char* kTooLargeToHoldWhole =
    "world has more than 2^30 voxels, too many to generate whole: such a world (.oescene) is "
    "streamed: the editor, apply, info, 'render --lod' and 'export --box' take it";

}  // namespace oe
