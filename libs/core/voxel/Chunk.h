#pragma once
// A cube of kChunkEdge^3 voxels. Either uniform (one voxel value, a few bytes) or dense
// (densities then materials, 2 bytes per voxel). Dense chunks that become uniform are compacted
// by compact(). A dense chunk also keeps, once asked, how many of its voxels are solid in each
// 8^3 block (for ambient occlusion), dropped whenever its densities may change.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "core/voxel/Coords.h"
#include "core/voxel/Voxel.h"

namespace oe {

// Solid voxels per block of kSolidBlockEdge^3, kSolidBlocks^3 blocks a chunk (x fastest).
inline constexpr int kSolidBlockEdge = 8;
inline constexpr int kSolidBlocks = kChunkEdge / kSolidBlockEdge;
inline constexpr int kSolidBlockVoxels = kSolidBlockEdge * kSolidBlockEdge * kSolidBlockEdge;
struct SolidCounts {
  uint16_t block[kSolidBlocks * kSolidBlocks * kSolidBlocks];
};

class Chunk {
 public:
  explicit Chunk(Voxel fill = kAirVoxel) : uniform_(fill) {}
  Chunk(const Chunk& o);
  Chunk& operator=(const Chunk& o);
  Chunk(Chunk&&) noexcept = default;
  Chunk& operator=(Chunk&&) noexcept = default;

  bool isUniform() const { return !data_; }
  // The single value of a uniform chunk (meaningless for a dense one).
  Voxel uniformValue() const { return uniform_; }

  Voxel get(int lx, int ly, int lz) const {
    if (!data_) return uniform_;
    int i = localIndex(lx, ly, lz);
    return {int8_t(data_->bytes[i]), data_->bytes[kChunkVoxels + i]};
  }
  void set(int lx, int ly, int lz, Voxel v);

  // A dense chunk's solid voxels per 8^3 block, counted on first use and kept until its densities
  // may change (set, fill, the mutable arrays). Safe to call from several threads at once, not
  // while the chunk is written. A uniform chunk has none: each block counts 0 or 512.
  const SolidCounts* solidCounts() const;
  // Forgets the counts (the next solidCounts() counts again).
  void dropSolidCounts() {
    if (data_) data_->countsState.store(kNoCounts, std::memory_order_relaxed);
  }

  // Dense arrays in x-fastest order; nullptr while uniform.
  const int8_t* densities() const { return data_ ? reinterpret_cast<const int8_t*>(data_->bytes) : nullptr; }
  const MaterialId* materials() const { return data_ ? data_->bytes + kChunkVoxels : nullptr; }
  // The dense payload: kChunkVoxels densities followed by kChunkVoxels materials; nullptr while uniform.
  const uint8_t* rawBytes() const { return data_ ? data_->bytes : nullptr; }
  uint8_t* mutableRawBytes() {
    densify();
    dropSolidCounts();
    return data_->bytes;
  }
  // Makes the chunk dense (expanding a uniform value) and returns writable arrays.
  int8_t* mutableDensities();
  MaterialId* mutableMaterials();

  void fill(Voxel v);
  // Turns a dense chunk whose voxels are all equal back into a uniform one. Returns true if it did.
  bool compact();
  // True if every voxel equals the first (also for dense chunks that were not compacted yet).
  bool allEqual(Voxel* value = nullptr) const;

  // Heap and object bytes this chunk holds.
  size_t memoryBytes() const { return sizeof(Chunk) + (data_ ? sizeof(Dense) : 0); }

 private:
  enum : uint8_t { kNoCounts, kCounting, kCounted };
  // A dense chunk's heap block: its voxels, then their solid counts once a reader made them (the
  // chunk itself stays 16 bytes: a world holds one per chunk of its box, most of them uniform).
  struct Dense {
    uint8_t bytes[2 * kChunkVoxels];
    SolidCounts counts;
    std::atomic<uint8_t> countsState{kNoCounts};
  };
  void densify();
  std::unique_ptr<Dense> data_;
  Voxel uniform_;
};

}  // namespace oe
