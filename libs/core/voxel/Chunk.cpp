#include "core/voxel/Chunk.h"

#include <cstring>

namespace oe {

Chunk::Chunk(const Chunk& o) : uniform_(o.uniform_) {
  if (o.data_) {
    data_ = std::make_unique_for_overwrite<uint8_t[]>(2 * kChunkVoxels);
    std::memcpy(data_.get(), o.data_.get(), 2 * kChunkVoxels);
  }
}

Chunk& Chunk::operator=(const Chunk& o) {
  if (this != &o) *this = Chunk(o);
  return *this;
}

void Chunk::densify() {
  if (data_) return;
  data_ = std::make_unique_for_overwrite<uint8_t[]>(2 * kChunkVoxels);
  std::memset(data_.get(), uint8_t(uniform_.density), kChunkVoxels);
  std::memset(data_.get() + kChunkVoxels, uniform_.material, kChunkVoxels);
}

void Chunk::set(int lx, int ly, int lz, Voxel v) {
  if (!data_) {
    if (v == uniform_) return;
    densify();
  }
  int i = localIndex(lx, ly, lz);
  data_[i] = uint8_t(v.density);
  data_[kChunkVoxels + i] = v.material;
}

int8_t* Chunk::mutableDensities() {
  densify();
  return reinterpret_cast<int8_t*>(data_.get());
}

MaterialId* Chunk::mutableMaterials() {
  densify();
  return data_.get() + kChunkVoxels;
}

void Chunk::fill(Voxel v) {
  data_.reset();
  uniform_ = v;
}

bool Chunk::allEqual(Voxel* value) const {
  if (!data_) {
    if (value) *value = uniform_;
    return true;
  }
  const uint8_t* d = data_.get();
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
