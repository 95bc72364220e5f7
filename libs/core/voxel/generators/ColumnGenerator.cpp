#include "core/voxel/generators/ColumnGenerator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>

namespace oe {
namespace {
// Distances beyond this (voxels) quantize to full air or full solid.
constexpr float kSaturation = float(kDensitySolid) / float(kDensityScale) + 0.5f;
constexpr int G = kChunkEdge + 2;  // height grid with one column of margin for the gradient
}  // namespace

// The per-column part of a chunk (heights, slopes, surface materials), which every chunk of one
// column shares: each thread keeps the last column it made, so generating a column's chunks one
// after another computes it once.
struct ColumnGenerator::Columns {
  uint64_t generator = 0;  // ColumnGenerator::id_; 0: empty
  int level = 0, x = 0, z = 0;
  float hmin = 0, hmax = 0;
  struct Col {
    float h, invLen;
    MaterialId surface;
  } cols[kChunkEdge * kChunkEdge];
};

namespace {
std::atomic<uint64_t> gNextGeneratorId{1};
}  // namespace

ColumnGenerator::ColumnGenerator(uint32_t seed, const Box& bounds)
    : seed_(seed), bounds_(bounds), id_(gNextGeneratorId.fetch_add(1)) {}

const ColumnGenerator::Columns& ColumnGenerator::columns(int level, int cx, int cz) const {
  thread_local std::unique_ptr<Columns> cache = std::make_unique<Columns>();
  Columns& k = *cache;
  if (k.generator == id_ && k.level == level && k.x == cx && k.z == cz) return k;
  const int step = 1 << level;
  const float fstep = float(step);
  const int ox = cx * kChunkEdge * step, oz = cz * kChunkEdge * step;
  float h[G * G];
  for (int z = 0; z < G; ++z)
    for (int x = 0; x < G; ++x) h[z * G + x] = height(float(ox + (x - 1) * step), float(oz + (z - 1) * step));
  k.hmin = 1e30f;
  k.hmax = -1e30f;
  for (int z = 0; z < kChunkEdge; ++z)
    for (int x = 0; x < kChunkEdge; ++x) {
      int i = (z + 1) * G + (x + 1);
      float gx = 0.5f * (h[i + 1] - h[i - 1]) / fstep, gz = 0.5f * (h[i + G] - h[i - G]) / fstep;
      float slope = std::sqrt(gx * gx + gz * gz);
      Columns::Col& col = k.cols[z * kChunkEdge + x];
      col.h = h[i];
      col.invLen = 1.0f / std::sqrt(1.0f + slope * slope);  // vertical to true distance
      col.surface = surfaceMaterial(float(ox + x * step), float(oz + z * step), h[i], slope);
      k.hmin = std::min(k.hmin, h[i]);
      k.hmax = std::max(k.hmax, h[i]);
    }
  k.generator = id_;
  k.level = level;
  k.x = cx;
  k.z = cz;
  return k;
}

void ColumnGenerator::generateLevelChunk(ChunkCoord c, int level, Chunk& out) const {
  // Level 0 must stay bit-identical to what scene files were written against (their generator
  // probe checks it): every step below multiplies or divides by exactly 1 there.
  const int step = 1 << level;
  const float fstep = float(step);
  IVec3 o = c.origin() * step;  // world voxel of sample (0, 0, 0)
  const Columns& k = columns(level, c.x, c.z);
  const auto& cols = k.cols;
  const float hmin = k.hmin, hmax = k.hmax;

  Box chunkBox{o, o + IVec3(kChunkEdge * step)};
  const float reach = featureDepth();
  bool features = level <= coarsest3DLevel() && has3D(chunkBox) && float(chunkBox.max.y) > hmin - reach;
  if (!features && float(o.y) > hmax + kSaturation * fstep) {
    out.fill({kDensityAir, cols[0].surface});
    return;
  }
  if (!features && float(o.y + kChunkEdge * step) < hmin - 2 * kSaturation * fstep) {
    out.fill({kDensitySolid, id(Material::Rock)});
    return;
  }

  int8_t* dens = out.mutableDensities();
  MaterialId* mats = out.mutableMaterials();
  for (int z = 0; z < kChunkEdge; ++z)
    for (int y = 0; y < kChunkEdge; ++y)
      for (int x = 0; x < kChunkEdge; ++x) {
        const Columns::Col& col = cols[z * kChunkEdge + x];
        float depth = col.h - float(o.y + y * step);
        float dist = depth * col.invLen;
        MaterialId m = col.surface;
        if (depth > 2.0f) {
          bool hard = m == id(Material::Rock) || m == id(Material::Snow);
          m = depth > 6.0f || hard ? id(Material::Rock) : m == id(Material::Sand) ? m : id(Material::Dirt);
        }
        if (features && depth < reach)
          apply3D({o.x + x * step, o.y + y * step, o.z + z * step}, depth, dist, m);
        int i = localIndex(x, y, z);
        dens[i] = quantizeDensity(dist / fstep);
        mats[i] = m;
      }
  out.compact();
}

}  // namespace oe
