#include <gtest/gtest.h>

#include "core/voxel/Coords.h"

namespace oe {
namespace {

TEST(Coords, FloorDivisionAndModulo) {
  EXPECT_EQ(floorDiv(-1, 32), -1);
  EXPECT_EQ(floorDiv(-32, 32), -1);
  EXPECT_EQ(floorDiv(-33, 32), -2);
  EXPECT_EQ(floorDiv(0, 32), 0);
  EXPECT_EQ(floorDiv(31, 32), 0);
  EXPECT_EQ(floorDiv(32, 32), 1);
  EXPECT_EQ(floorMod(-1, 32), 31);
  EXPECT_EQ(floorMod(-32, 32), 0);
  EXPECT_EQ(floorMod(-33, 32), 31);
  EXPECT_EQ(floorMod(33, 32), 1);
}

struct Expect {
  int world, chunk, local;
};

TEST(Coords, ChunkAndLocalOnEveryAxis) {
  const Expect cases[] = {{-1, -1, 31}, {-32, -1, 0}, {-33, -2, 31}, {0, 0, 0}, {31, 0, 31}, {32, 1, 0}};
  for (int axis = 0; axis < 3; ++axis) {
    for (const Expect& e : cases) {
      IVec3 p(5, -7, 40);  // the other axes keep arbitrary values, including negative ones
      p[axis] = e.world;
      ChunkCoord c = chunkOf(p);
      IVec3 l = localOf(p);
      int cs[3] = {c.x, c.y, c.z};
      EXPECT_EQ(cs[axis], e.chunk) << "axis " << axis << " world " << e.world;
      EXPECT_EQ(l[axis], e.local) << "axis " << axis << " world " << e.world;
      // Round trip: chunk origin + local gives the world coordinate back, on all axes.
      EXPECT_EQ(c.origin() + l, p);
      EXPECT_EQ(cs[axis], floorDiv(e.world, kChunkEdge));
    }
  }
}

TEST(Coords, RoundTripOverARange) {
  for (int v = -100; v <= 100; ++v) {
    IVec3 p(v, -v, v * 3);
    EXPECT_EQ(chunkOf(p).origin() + localOf(p), p);
    IVec3 l = localOf(p);
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(l[i], 0);
      EXPECT_LT(l[i], kChunkEdge);
    }
  }
}

TEST(Coords, BoxIntersectAndVolume) {
  Box a{{-10, -10, -10}, {10, 10, 10}}, b{{0, 5, -20}, {20, 30, 0}};
  Box c = a.intersect(b);
  EXPECT_EQ(c.min, IVec3(0, 5, -10));
  EXPECT_EQ(c.max, IVec3(10, 10, 0));
  EXPECT_EQ(c.volume(), 10 * 5 * 10);
  EXPECT_TRUE((Box{{0, 0, 0}, {0, 1, 1}}).empty());
}

}  // namespace
}  // namespace oe
