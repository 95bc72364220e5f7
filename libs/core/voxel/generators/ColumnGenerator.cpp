#include "core/voxel/generators/ColumnGenerator.h"

#include <algorithm>
#include <cmath>

namespace oe {
namespace {
// Distances beyond this (voxels) quantize to full air or full solid.
constexpr float kSaturation = float(kDensitySolid) / float(kDensityScale) + 0.5f;
constexpr int G = kChunkEdge + 2;  // height grid with one column of margin for the gradient
}  // namespace

void ColumnGenerator::generateChunk(ChunkCoord c, Chunk& out) const {
  IVec3 o = c.origin();
  float h[G * G];
  for (int z = 0; z < G; ++z)
    for (int x = 0; x < G; ++x) h[z * G + x] = height(float(o.x + x - 1), float(o.z + z - 1));

  struct Col {
    float h, invLen;
    MaterialId surface;
  } cols[kChunkEdge * kChunkEdge];
  float hmin = 1e30f, hmax = -1e30f;
  for (int z = 0; z < kChunkEdge; ++z)
    for (int x = 0; x < kChunkEdge; ++x) {
      int i = (z + 1) * G + (x + 1);
      float gx = 0.5f * (h[i + 1] - h[i - 1]), gz = 0.5f * (h[i + G] - h[i - G]);
      float slope = std::sqrt(gx * gx + gz * gz);
      Col& col = cols[z * kChunkEdge + x];
      col.h = h[i];
      col.invLen = 1.0f / std::sqrt(1.0f + slope * slope);  // vertical to true distance
      col.surface = surfaceMaterial(float(o.x + x), float(o.z + z), h[i], slope);
      hmin = std::min(hmin, h[i]);
      hmax = std::max(hmax, h[i]);
    }

  Box chunkBox{o, o + IVec3(kChunkEdge)};
  bool features = has3D(chunkBox);
  if (!features && float(o.y) > hmax + kSaturation) {
    out.fill({kDensityAir, cols[0].surface});
    return;
  }
  if (!features && float(o.y + kChunkEdge) < hmin - 2 * kSaturation) {
    out.fill({kDensitySolid, id(Material::Rock)});
    return;
  }

  int8_t* dens = out.mutableDensities();
  MaterialId* mats = out.mutableMaterials();
  for (int z = 0; z < kChunkEdge; ++z)
    for (int y = 0; y < kChunkEdge; ++y)
      for (int x = 0; x < kChunkEdge; ++x) {
        const Col& col = cols[z * kChunkEdge + x];
        float depth = col.h - float(o.y + y);
        float dist = depth * col.invLen;
        MaterialId m = col.surface;
        if (depth > 2.0f) {
          bool hard = m == id(Material::Rock) || m == id(Material::Snow);
          m = depth > 6.0f || hard ? id(Material::Rock) : m == id(Material::Sand) ? m : id(Material::Dirt);
        }
        if (features) apply3D({o.x + x, o.y + y, o.z + z}, dist, m);
        int i = localIndex(x, y, z);
        dens[i] = quantizeDensity(dist);
        mats[i] = m;
      }
  out.compact();
}

}  // namespace oe
