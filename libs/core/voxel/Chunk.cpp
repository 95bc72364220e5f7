#include "core/voxel/Chunk.h"

#include <cstring>
#include <thread>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace oe {

Chunk::Chunk(const Chunk& o) : uniform_(o.uniform_) {
  if (o.data_) {
    data_ = std::make_unique_for_overwrite<Dense>();  // the counts' state starts at none
    std::memcpy(data_->bytes, o.data_->bytes, sizeof data_->bytes);
  }
}

Chunk& Chunk::operator=(const Chunk& o) {
  if (this != &o) *this = Chunk(o);
  return *this;
}

namespace {

// Solid voxels per 8^3 block of a dense chunk's densities.
void countSolid(const int8_t* d, SolidCounts& out) {
#if defined(__SSE2__)
  static_assert(kSolidBlocks == 4 && kChunkEdge == 32);
  // In memory order (the prefetcher follows it): per slab of 8 planes, each row's solid voxels
  // counted per x in byte lanes (at most 64 a block), one pair of registers per block row; then
  // each 8 lanes summed (psadbw) is one block's count.
  const __m128i zero = _mm_setzero_si128(), iso = _mm_set1_epi8(int8_t(kIsoValue));
  for (int bz = 0; bz < kSolidBlocks; ++bz) {
    __m128i lo[kSolidBlocks], hi[kSolidBlocks];
    for (int by = 0; by < kSolidBlocks; ++by) lo[by] = hi[by] = zero;
    for (int z = bz * kSolidBlockEdge; z < (bz + 1) * kSolidBlockEdge; ++z)
      for (int y = 0; y < kChunkEdge; ++y) {
        const auto* row = reinterpret_cast<const __m128i*>(d + localIndex(0, y, z));
        int by = y / kSolidBlockEdge;
        // A solid voxel compares as -1: subtracting it counts one.
        lo[by] = _mm_sub_epi8(lo[by], _mm_cmpgt_epi8(_mm_loadu_si128(row), iso));
        hi[by] = _mm_sub_epi8(hi[by], _mm_cmpgt_epi8(_mm_loadu_si128(row + 1), iso));
      }
    for (int by = 0; by < kSolidBlocks; ++by) {
      uint16_t* block = out.block + kSolidBlocks * (by + kSolidBlocks * bz);
      __m128i sl = _mm_sad_epu8(lo[by], zero), sh = _mm_sad_epu8(hi[by], zero);
      block[0] = uint16_t(_mm_cvtsi128_si32(sl));
      block[1] = uint16_t(_mm_cvtsi128_si32(_mm_srli_si128(sl, 8)));
      block[2] = uint16_t(_mm_cvtsi128_si32(sh));
      block[3] = uint16_t(_mm_cvtsi128_si32(_mm_srli_si128(sh, 8)));
    }
  }
#else
  for (uint16_t& b : out.block) b = 0;
  for (int z = 0; z < kChunkEdge; ++z)
    for (int y = 0; y < kChunkEdge; ++y)
      for (int x = 0; x < kChunkEdge; ++x) {
        uint16_t& b = out.block[x / kSolidBlockEdge +
                                kSolidBlocks * (y / kSolidBlockEdge + kSolidBlocks * (z / kSolidBlockEdge))];
        b = uint16_t(b + (d[localIndex(x, y, z)] > kIsoValue));
      }
#endif
}

}  // namespace

const SolidCounts* Chunk::solidCounts() const {
  if (!data_) return nullptr;
  std::atomic<uint8_t>& state = data_->countsState;
  uint8_t seen = state.load(std::memory_order_acquire);
  if (seen == kCounted) return &data_->counts;
  if (seen == kNoCounts && state.compare_exchange_strong(seen, kCounting, std::memory_order_acquire)) {
    countSolid(densities(), data_->counts);
    state.store(kCounted, std::memory_order_release);
    return &data_->counts;
  }
  // Another reader is counting: about a microsecond.
  while (state.load(std::memory_order_acquire) != kCounted) std::this_thread::yield();
  return &data_->counts;
}

void Chunk::densify() {
  if (data_) return;
  data_ = std::make_unique_for_overwrite<Dense>();
  std::memset(data_->bytes, uint8_t(uniform_.density), kChunkVoxels);
  std::memset(data_->bytes + kChunkVoxels, uniform_.material, kChunkVoxels);
}

void Chunk::set(int lx, int ly, int lz, Voxel v) {
  if (!data_) {
    if (v == uniform_) return;
    densify();
  }
  dropSolidCounts();
  int i = localIndex(lx, ly, lz);
  data_->bytes[i] = uint8_t(v.density);
  data_->bytes[kChunkVoxels + i] = v.material;
}

int8_t* Chunk::mutableDensities() {
  densify();
  dropSolidCounts();
  return reinterpret_cast<int8_t*>(data_->bytes);
}

MaterialId* Chunk::mutableMaterials() {
  densify();
  return data_->bytes + kChunkVoxels;
}

void Chunk::fill(Voxel v) {
  dropSolidCounts();
  data_.reset();
  uniform_ = v;
}

bool Chunk::allEqual(Voxel* value) const {
  if (!data_) {
    if (value) *value = uniform_;
    return true;
  }
  const uint8_t* d = data_->bytes;
  const uint8_t* m = d + kChunkVoxels;
  // Compare against the first byte 8 bytes at a time.
  uint64_t dw = 0x0101010101010101ull * d[0], mw = 0x0101010101010101ull * m[0];
  for (int i = 0; i < kChunkVoxels; i += 8) {
    uint64_t a, b;
    std::memcpy(&a, d + i, 8);
    std::memcpy(&b, m + i, 8);
    if (a != dw || b != mw) return false;
  }
  if (value) *value = {int8_t(d[0]), m[0]};
  return true;
}

bool Chunk::compact() {
  Voxel v;
  if (!data_ || !allEqual(&v)) return false;
  fill(v);
  return true;
}

}  // namespace oe
