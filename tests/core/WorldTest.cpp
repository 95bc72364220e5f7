#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/voxel/World.h"

namespace oe {
namespace {

Box testBounds() {
  return {{-64, -32, -64}, {64, 64, 32}};
}

TEST(World, OutsideReadsAirAndWritesAreClipped) {
  World w(testBounds());
  EXPECT_EQ(w.get({-65, 0, 0}), kAirVoxel);
  EXPECT_FALSE(w.set({64, 0, 0}, {100, 1}));
  EXPECT_FALSE(w.set({0, -33, 0}, {100, 1}));
  EXPECT_TRUE(w.set({-64, -32, -64}, {100, 1}));
  EXPECT_EQ(w.get({-64, -32, -64}), (Voxel{100, 1}));
  EXPECT_EQ(w.get({63, 63, 31}), kAirVoxel);
}

TEST(World, RegionRoundTripAcrossChunksAndZero) {
  World w(testBounds());
  Box box{{-40, -5, -3}, {10, 40, 20}};
  std::vector<Voxel> in(size_t(box.volume()));
  for (size_t i = 0; i < in.size(); ++i) in[i] = {int8_t(int(i * 7 % 255) - 127), MaterialId(i % 13)};
  w.writeVoxels(box, in.data());
  std::vector<Voxel> out(in.size());
  w.readVoxels(box, out.data());
  EXPECT_EQ(in, out);
  std::vector<int8_t> dens(in.size());
  w.readDensities(box, dens.data());
  for (size_t i = 0; i < in.size(); ++i) ASSERT_EQ(dens[i], in[i].density);
  // Single voxel reads agree with the region.
  EXPECT_EQ(w.get({-40, -5, -3}), in[0]);
}

TEST(World, RegionReadPadsOutsideWithAir) {
  World w(testBounds());
  w.set({-64, 0, 0}, {50, 2});
  Box box{{-66, 0, 0}, {-63, 1, 1}};
  std::vector<Voxel> out(3);
  w.readVoxels(box, out.data());
  EXPECT_EQ(out[0], kAirVoxel);
  EXPECT_EQ(out[1], kAirVoxel);
  EXPECT_EQ(out[2], (Voxel{50, 2}));
}

TEST(World, WritesDirtyTheChunkAndNeighboursWhoseApronSeesIt) {
  World w(testBounds());
  for (ChunkCoord c : w.dirtyChunks()) w.clearDirty(c);
  EXPECT_TRUE(w.dirtyChunks().empty());
  w.set({0, 0, 0}, {10, 0});  // corner of 8 chunks: all of them, and those whose apron reaches it
  auto d = w.dirtyChunks();
  EXPECT_TRUE(std::find(d.begin(), d.end(), ChunkCoord{0, 0, 0}) != d.end());
  EXPECT_TRUE(std::find(d.begin(), d.end(), ChunkCoord{-1, -1, -1}) != d.end());
  EXPECT_EQ(d.size(), 8u);
  for (ChunkCoord c : d) w.clearDirty(c);
  w.set({15, 15, 15}, {10, 0});  // the middle of a chunk: those whose mesh reads it (kMeshReach)
  d = w.dirtyChunks();
  ASSERT_EQ(kMeshReach, 16);
  EXPECT_EQ(d.size(), 8u);
  EXPECT_TRUE(std::find(d.begin(), d.end(), ChunkCoord{-1, -1, -1}) != d.end()) << "reaches x = -1";
  EXPECT_TRUE(std::find(d.begin(), d.end(), ChunkCoord{1, 1, 0}) == d.end()) << "x = 31 is less than 32";
  for (ChunkCoord c : d) w.clearDirty(c);
  w.set({16, 16, -16}, {10, 0});  // x and y: [0, 33), z: [-32, 1)
  d = w.dirtyChunks();
  EXPECT_EQ(d.size(), 8u);
  EXPECT_TRUE(std::find(d.begin(), d.end(), ChunkCoord{1, 1, 0}) != d.end());
  EXPECT_TRUE(std::find(d.begin(), d.end(), ChunkCoord{0, 0, -1}) != d.end());
}

TEST(World, DirtyChunksKnowWhichVoxelsWereWritten) {
  World w(testBounds());
  EXPECT_EQ(w.dirtyBox({0, 0, 0}), (Box{{0, 0, 0}, {32, 32, 32}})) << "new: the whole chunk";
  for (ChunkCoord c : w.dirtyChunks()) w.clearDirty(c);
  w.set({16, 16, 16}, {10, 0});
  w.set({20, 17, 16}, {10, 0});
  EXPECT_EQ(w.dirtyBox({0, 0, 0}), (Box{{16, 16, 16}, {21, 18, 17}})) << "the union of the writes";
  w.set({33, 16, 16}, {10, 0});  // in the next chunk, within this one's reach
  EXPECT_EQ(w.dirtyBox({0, 0, 0}), (Box{{16, 16, 16}, {34, 18, 17}}));
  EXPECT_EQ(w.dirtyBox({1, 0, 0}), (Box{{16, 16, 16}, {34, 18, 17}})) << "all three within its reach";
  w.set({50, 16, 16}, {10, 0});  // beyond the first chunk's reach (x < 48)
  EXPECT_EQ(w.dirtyBox({0, 0, 0}), (Box{{16, 16, 16}, {34, 18, 17}}));
  EXPECT_EQ(w.dirtyBox({1, 0, 0}), (Box{{16, 16, 16}, {51, 18, 17}}));
  w.clearDirty({0, 0, 0});
  w.set({1, 1, 1}, {10, 0});
  EXPECT_EQ(w.dirtyBox({0, 0, 0}), (Box{{1, 1, 1}, {2, 2, 2}})) << "cleared, only what came after";
  w.markAllDirty();
  w.set({1, 1, 1}, {10, 0});
  EXPECT_EQ(w.dirtyBox({0, 0, 0}), (Box{{0, 0, 0}, {32, 32, 32}})) << "all dirty: not known";
}

TEST(World, HashIgnoresStorageAndSeesEveryVoxel) {
  World a(testBounds()), b(testBounds());
  EXPECT_EQ(a.contentHash(), b.contentHash());
  a.set({5, 5, 5}, {10, 1});
  EXPECT_NE(a.contentHash(), b.contentHash());
  a.set({5, 5, 5}, kAirVoxel);  // dense but all air: same logical content
  EXPECT_FALSE(a.chunk({0, 0, 0})->isUniform());
  EXPECT_EQ(a.contentHash(), b.contentHash());
  EXPECT_EQ(a.compactAll(), 1u);
  EXPECT_EQ(a.contentHash(), b.contentHash());
  a.set({-1, -1, -1}, {kDensityAir, 1});  // material alone changes the hash
  EXPECT_NE(a.contentHash(), b.contentHash());
}

TEST(World, ChunksThatBecomeUniformAfterWritesAreCompacted) {
  World w(testBounds());
  Box box{{0, 0, 0}, {32, 32, 32}};  // exactly chunk (0, 0, 0)
  std::vector<Voxel> v(size_t(box.volume()), Voxel{kDensitySolid, 3});
  v[100] = {10, 1};
  w.writeVoxels(box, v.data());
  EXPECT_FALSE(w.chunk({0, 0, 0})->isUniform());
  v[100] = {kDensitySolid, 3};
  w.writeVoxels(box, v.data());
  EXPECT_TRUE(w.chunk({0, 0, 0})->isUniform());
  EXPECT_EQ(w.get({5, 5, 5}), (Voxel{kDensitySolid, 3}));
}

TEST(World, ValidatesBounds) {
  EXPECT_STREQ(validateWorldBounds({{0, 0, 0}, {32, 32, 32}}), "");
  EXPECT_STRNE(validateWorldBounds({{0, 0, 0}, {0, 32, 32}}), "");
  EXPECT_STRNE(validateWorldBounds({{0, 0, 0}, {33, 32, 32}}), "");
  EXPECT_STRNE(validateWorldBounds({{0, 0, 0}, {8192, 8192, 8192}}), "");
  // 16384 x 1024 x 16384 is the largest box; of it, at most 2^30 voxels may be generated whole.
  EXPECT_STREQ(validateWorldBounds({{-8192, 0, -8192}, {8192, 1024, 8192}}), "");
  EXPECT_STRNE(validateWorldBounds({{-8192, 0, -8192}, {8192, 1056, 8192}}), "");
  EXPECT_STRNE(validateWorldBounds({{0, 0, 0}, {32, 1 << 24, 512}}), "");  // tall: per axis too
  EXPECT_STRNE(validateWorldBounds({{0, 0, 0}, {1 << 24, 512, 32}}), "");  // long
  EXPECT_STREQ(validateWorldBounds({{0, 0, 0}, {256, 4096, 256}}), "");    // tall heightmaps still open
  EXPECT_STREQ(validateWholeWorld({{-8192, 0, -8192}, {8192, 1024, 8192}}), kTooLargeToHoldWhole);
  EXPECT_STREQ(validateWholeWorld({{0, 0, 0}, {2048, 256, 2048}}), "");
  EXPECT_STRNE(validateWholeWorld({{0, 0, 0}, {33, 32, 32}}), "");
  // Chunk slots of the largest box: 64-bit indices.
  World huge({{-8192, 0, -8192}, {8192, 1024, 8192}});
  EXPECT_EQ(huge.chunkCount(), size_t(512) * 32 * 512);
  ChunkCoord last{255, 31, 255};
  EXPECT_EQ(huge.chunkAt(huge.chunkIndex(last)), last);
  EXPECT_EQ(huge.get({8191, 1023, 8191}), kAirVoxel);
  EXPECT_TRUE(huge.set({8191, 1023, 8191}, {kDensitySolid, 2}));
  EXPECT_EQ(huge.get({8191, 1023, 8191}), (Voxel{kDensitySolid, 2}));
  // Found by fuzzing: sizes whose product overflows 64 bits must not pass as small.
  EXPECT_STRNE(validateWorldBounds({{-(1 << 21), -(1 << 21), -(1 << 21)}, {1 << 21, 1 << 21, 1 << 21}}), "");
  EXPECT_STRNE(validateWorldBounds({{0, 0, 0}, {1 << 24, 1 << 24, 1 << 24}}), "");
}

}  // namespace
}  // namespace oe
