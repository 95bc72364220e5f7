#pragma once
// World <-> chunk <-> local voxel coordinates. Floor division, so negative coordinates work.
#include <cstdint>
#include <functional>

#include <glm/vec3.hpp>

namespace oe {

inline constexpr int kChunkShift = 5;
inline constexpr int kChunkEdge = 1 << kChunkShift;  // voxels along each chunk axis
inline constexpr int kChunkMask = kChunkEdge - 1;
inline constexpr int kChunkVoxels = kChunkEdge * kChunkEdge * kChunkEdge;

using IVec3 = glm::ivec3;

// Floor division and its non-negative remainder, for any sign of a; b > 0.
constexpr int floorDiv(int a, int b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }
constexpr int floorMod(int a, int b) { return a - floorDiv(a, b) * b; }

struct ChunkCoord {
  int x = 0, y = 0, z = 0;
  friend bool operator==(const ChunkCoord&, const ChunkCoord&) = default;
  friend auto operator<=>(const ChunkCoord& a, const ChunkCoord& b) {
    if (auto c = a.z <=> b.z; c != 0) return c;
    if (auto c = a.y <=> b.y; c != 0) return c;
    return a.x <=> b.x;
  }
  IVec3 origin() const { return {x * kChunkEdge, y * kChunkEdge, z * kChunkEdge}; }
};

// Arithmetic shift is floor division by a power of two for negative values too (C++20 guarantees it).
constexpr ChunkCoord chunkOf(IVec3 p) { return {p.x >> kChunkShift, p.y >> kChunkShift, p.z >> kChunkShift}; }
constexpr IVec3 localOf(IVec3 p) { return {p.x & kChunkMask, p.y & kChunkMask, p.z & kChunkMask}; }
constexpr int localIndex(int x, int y, int z) { return x + kChunkEdge * (y + kChunkEdge * z); }

struct ChunkCoordHash {
  size_t operator()(const ChunkCoord& c) const {
    uint64_t h = uint64_t(uint32_t(c.x)) * 0x9E3779B97F4A7C15ull;
    h ^= uint64_t(uint32_t(c.y)) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= uint64_t(uint32_t(c.z)) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return size_t(h ^ (h >> 29));
  }
};

// Half-open integer box [min, max) in voxel coordinates.
struct Box {
  IVec3 min{0}, max{0};
  bool empty() const { return max.x <= min.x || max.y <= min.y || max.z <= min.z; }
  IVec3 size() const { return max - min; }
  int64_t volume() const {
    return empty() ? 0 : int64_t(max.x - min.x) * (max.y - min.y) * (max.z - min.z);
  }
  bool contains(IVec3 p) const {
    return p.x >= min.x && p.y >= min.y && p.z >= min.z && p.x < max.x && p.y < max.y && p.z < max.z;
  }
  Box intersect(const Box& o) const;
  // The smallest box holding both (an empty one adds nothing).
  Box unite(const Box& o) const;
  friend bool operator==(const Box&, const Box&) = default;
};

inline Box Box::intersect(const Box& o) const {
  Box r;
  for (int i = 0; i < 3; ++i) {
    r.min[i] = min[i] > o.min[i] ? min[i] : o.min[i];
    r.max[i] = max[i] < o.max[i] ? max[i] : o.max[i];
  }
  return r;
}

inline Box Box::unite(const Box& o) const {
  if (o.empty()) return *this;
  if (empty()) return o;
  Box r;
  for (int i = 0; i < 3; ++i) {
    r.min[i] = min[i] < o.min[i] ? min[i] : o.min[i];
    r.max[i] = max[i] > o.max[i] ? max[i] : o.max[i];
  }
  return r;
}

}  // namespace oe
