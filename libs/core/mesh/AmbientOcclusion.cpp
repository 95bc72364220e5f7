#include "core/mesh/AmbientOcclusion.h"

#include <algorithm>
#include <cmath>

#include "core/voxel/World.h"

namespace oe {
namespace {

// Blocks gathered per axis: those within kOcclusionReach samples of the chunk.
constexpr int kReachBlocks = kOcclusionReach / kSolidBlockEdge;
constexpr int kGather = kSolidBlocks + 2 * kReachBlocks;
constexpr int kTable = kGather + 1;  // the summed-area table has a row of zeros in front
static_assert(kOcclusionReach % kSolidBlockEdge == 0 && kReachBlocks <= kSolidBlocks);
static_assert(AmbientOcclusion::kLatticeStep == kSolidBlockEdge, "lattice points lie on block corners");
static_assert(kReachBlocks == 2);

struct Table {
  int32_t s[kTable][kTable][kTable];  // s[z][y][x]: solid voxels of the blocks before (x, y, z)
};

// The summed-area table of the solid counts of the blocks within reach of the neighbourhood's
// middle chunk: gathered block g (0 .. kGather - 1 on each axis) starts kOcclusionReach samples
// before the chunk plus g blocks.
void gatherCounts(const AmbientOcclusion::Block& block, Table& t) {
  for (int z = 0; z < kTable; ++z)
    for (int y = 0; y < kTable; ++y) t.s[z][y][0] = 0;
  for (int y = 0; y < kTable; ++y)
    for (int x = 0; x < kTable; ++x) t.s[0][y][x] = 0;
  for (int z = 0; z < kTable; ++z)
    for (int x = 0; x < kTable; ++x) t.s[z][0][x] = 0;
  // Each chunk's counts, or its uniform count, looked up once.
  const uint16_t* counts[3][3][3];
  uint16_t uniform[3][3][3];
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) {
        const Chunk* ch = block[z][y][x];
        const SolidCounts* c = ch ? ch->solidCounts() : nullptr;
        counts[z][y][x] = c ? c->block : nullptr;
        uniform[z][y][x] = ch && !c && ch->uniformValue().solid() ? uint16_t(kSolidBlockVoxels) : 0;
      }
  constexpr int kFirst = kSolidBlocks - kReachBlocks;  // block of the chunk before that g = 0 is
  static_assert(kFirst >= 0);
  for (int gz = 0; gz < kGather; ++gz) {
    int cz = (gz + kFirst) / kSolidBlocks, bz = (gz + kFirst) % kSolidBlocks;
    for (int gy = 0; gy < kGather; ++gy) {
      int cy = (gy + kFirst) / kSolidBlocks, by = (gy + kFirst) % kSolidBlocks;
      for (int gx = 0; gx < kGather; ++gx) {
        int cx = (gx + kFirst) / kSolidBlocks, bx = (gx + kFirst) % kSolidBlocks;
        const uint16_t* c = counts[cz][cy][cx];
        t.s[gz + 1][gy + 1][gx + 1] =
            c ? c[bx + kSolidBlocks * (by + kSolidBlocks * bz)] : uniform[cz][cy][cx];
      }
    }
  }
  // Prefix sums along x, then y, then z.
  for (int z = 1; z < kTable; ++z)
    for (int y = 1; y < kTable; ++y)
      for (int x = 1; x < kTable; ++x) t.s[z][y][x] += t.s[z][y][x - 1];
  for (int z = 1; z < kTable; ++z)
    for (int y = 1; y < kTable; ++y)
      for (int x = 1; x < kTable; ++x) t.s[z][y][x] += t.s[z][y - 1][x];
  for (int z = 1; z < kTable; ++z)
    for (int y = 1; y < kTable; ++y)
      for (int x = 1; x < kTable; ++x) t.s[z][y][x] += t.s[z - 1][y][x];
}

}  // namespace

AmbientOcclusion::AmbientOcclusion(const Block& block) {
  Table t;
  gatherCounts(block, t);
  // Lattice point k lies at local sample 8k: the corner between gathered blocks k + 1 and k + 2.
  // Its boxes span one and two blocks on each side.
  auto solidIn = [&](int kx, int ky, int kz, int half) {
    int x0 = kx + kReachBlocks - half, y0 = ky + kReachBlocks - half, z0 = kz + kReachBlocks - half;
    int x1 = x0 + 2 * half, y1 = y0 + 2 * half, z1 = z0 + 2 * half;
    return t.s[z1][y1][x1] - t.s[z0][y1][x1] - t.s[z1][y0][x1] - t.s[z1][y1][x0] + t.s[z0][y0][x1] +
           t.s[z0][y1][x0] + t.s[z1][y0][x0] - t.s[z0][y0][x0];
  };
  // The mean of the two boxes' solid shares: (n16 / 16^3 + n32 / 32^3) / 2.
  constexpr int kSmall = 8 * kSolidBlockVoxels, kLarge = 64 * kSolidBlockVoxels;
  static_assert(kLarge == 8 * kSmall);
  constexpr float kPerVoxel = 1.0f / float(2 * kLarge);
  float points[kLattice][kLattice][kLattice];  // [z][y][x]
  for (int kz = 0; kz < kLattice; ++kz)
    for (int ky = 0; ky < kLattice; ++ky)
      for (int kx = 0; kx < kLattice; ++kx)
        points[kz][ky][kx] = float(8 * solidIn(kx, ky, kz, 1) + solidIn(kx, ky, kz, 2)) * kPerVoxel;
  for (int cz = 0; cz < kLattice; ++cz)
    for (int cy = 0; cy < kLattice; ++cy)
      for (int cx = 0; cx < kLattice; ++cx) {
        float* c = cells_[cx + kLattice * (cy + kLattice * cz)];
        for (int i = 0; i < 8; ++i) {
          int x = std::min(cx + (i >> 2), kLattice - 1), y = std::min(cy + (i & 1), kLattice - 1),
              z = std::min(cz + ((i >> 1) & 1), kLattice - 1);
          c[i] = points[z][y][x];
        }
      }
}

}  // namespace oe
