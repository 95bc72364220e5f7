#include <gtest/gtest.h>

#include "core/voxel/Chunk.h"

namespace oe {
namespace {

TEST(Chunk, UniformUntilWrittenThenCompactsBack) {
  Chunk c;
  EXPECT_TRUE(c.isUniform());
  EXPECT_LE(c.memoryBytes(), 32u);  // a few bytes for an all-air chunk
  c.set(3, 4, 5, kAirVoxel);  // writing the same value keeps it uniform
  EXPECT_TRUE(c.isUniform());
  c.set(3, 4, 5, {40, 2});
  EXPECT_FALSE(c.isUniform());
  EXPECT_EQ(c.get(3, 4, 5), (Voxel{40, 2}));
  EXPECT_EQ(c.get(3, 4, 6), kAirVoxel);
  EXPECT_FALSE(c.compact());
  c.set(3, 4, 5, kAirVoxel);
  EXPECT_TRUE(c.compact());
  EXPECT_TRUE(c.isUniform());
  EXPECT_EQ(c.uniformValue(), kAirVoxel);
}

TEST(Chunk, DenseChunkIsWithinThreeBytesPerVoxel) {
  Chunk c({kDensitySolid, 2});
  c.set(0, 0, 0, {-5, 1});
  EXPECT_LE(double(c.memoryBytes()) / kChunkVoxels, 3.0);
  EXPECT_EQ(c.get(31, 31, 31), (Voxel{kDensitySolid, 2}));  // the uniform value was expanded
}

TEST(Chunk, CopyIsDeep) {
  Chunk a;
  a.set(1, 1, 1, {10, 3});
  Chunk b = a;
  b.set(1, 1, 1, {20, 4});
  EXPECT_EQ(a.get(1, 1, 1), (Voxel{10, 3}));
  EXPECT_EQ(b.get(1, 1, 1), (Voxel{20, 4}));
}

TEST(Chunk, QuantizeDensityClampsAndHandlesNaN) {
  EXPECT_EQ(quantizeDensity(0.0f), 0);
  EXPECT_EQ(quantizeDensity(1.0f), kDensityScale);
  EXPECT_EQ(quantizeDensity(-1.0f), -kDensityScale);
  EXPECT_EQ(quantizeDensity(1e9f), kDensitySolid);
  EXPECT_EQ(quantizeDensity(-1e9f), kDensityAir);
  EXPECT_EQ(quantizeDensity(std::numeric_limits<float>::quiet_NaN()), kDensityAir);
}

}  // namespace
}  // namespace oe
