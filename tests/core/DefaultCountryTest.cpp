// The default preset from version 3 on a world wider than 256: the hand-made middle as the 256 m
// world has it, in country kilometres across (mountains, a lake bed, cliffs, caves).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/common.hpp>

#include "core/voxel/Materials.h"
#include "core/voxel/generators/Generator.h"
#include "core/voxel/generators/Presets.h"

namespace oe {
namespace {

std::unique_ptr<Generator> defaultGenerator(IVec3 size, int version) {
  std::string err;
  auto g = makeGenerator("default", 1, presetBounds("default", size), &err, version);
  EXPECT_TRUE(g) << err;
  return g;
}

uint64_t chunkHash(const Generator& g, ChunkCoord c, int level = 0) {
  World w({IVec3(0), IVec3(kChunkEdge)});
  g.generateLevelChunk(c, level, *w.chunk({0, 0, 0}));
  return w.contentHash();
}

constexpr IVec3 kSmall{256, 128, 256}, kLarge{4096, 256, 4096};

TEST(DefaultCountry, SmallWorldsAreAsVersion2MadeThem) {
  auto v2 = defaultGenerator(kSmall, 2), v3 = defaultGenerator(kSmall, 3);
  Box cb = World(presetBounds("default", kSmall)).chunkBox();
  for (int z = cb.min.z; z < cb.max.z; ++z)
    for (int y = cb.min.y; y < cb.max.y; ++y)
      for (int x = cb.min.x; x < cb.max.x; ++x)
        ASSERT_EQ(chunkHash(*v2, {x, y, z}), chunkHash(*v3, {x, y, z})) << x << "," << y << "," << z;
}

TEST(DefaultCountry, TheMiddleOfALargeWorldIsTheSmallWorld) {
  auto small = defaultGenerator(kSmall, 3), large = defaultGenerator(kLarge, 3);
  DefaultLandmarks a = defaultLandmarks(1, presetBounds("default", kSmall), 3);
  DefaultLandmarks b = defaultLandmarks(1, presetBounds("default", kLarge), 3);
  EXPECT_EQ(a.caveMouth, b.caveMouth);
  EXPECT_EQ(a.meadow, b.meadow);
  EXPECT_EQ(a.width, 256.0f);
  // The chunks of the cave mouth, the tunnel, the meadow and the plateau, voxel for voxel.
  for (glm::vec3 p : {a.caveMouth, a.caveMouth + 20.0f * a.caveInward, a.meadow, a.plateau, a.valley})
    for (int dy = -1; dy <= 1; ++dy) {
      ChunkCoord c = chunkOf(IVec3(glm::floor(p)));
      c.y += dy;
      if (c.y < 0 || c.y >= kSmall.y / kChunkEdge) continue;
      EXPECT_EQ(chunkHash(*small, c), chunkHash(*large, c)) << p.x << ", " << p.y << ", " << p.z;
    }
  // Version 2 scaled the features to the world instead: its large world's middle differs.
  auto v2 = defaultGenerator(kLarge, 2);
  ChunkCoord m = chunkOf(IVec3(glm::floor(a.caveMouth)));
  EXPECT_NE(chunkHash(*v2, m), chunkHash(*large, m));
}

// The surface height and material of every column sampled every 16 voxels (level 4).
struct Column {
  float x, z;
  int top;
  MaterialId material;
};
std::vector<Column> coarseColumns(const Generator& g, IVec3 size) {
  constexpr int kLevel = 4, kStep = 1 << kLevel;
  Box b = presetBounds("default", size);
  std::vector<Column> out;
  World w({IVec3(0), IVec3(kChunkEdge)});
  Chunk& ch = *w.chunk({0, 0, 0});
  int span = kChunkEdge * kStep;
  for (int cz = b.min.z / span; cz < b.max.z / span; ++cz)
    for (int cx = b.min.x / span; cx < b.max.x / span; ++cx) {
      g.generateLevelChunk({cx, 0, cz}, kLevel, ch);  // 512 voxels high: the whole world
      for (int z = 0; z < kChunkEdge; ++z)
        for (int x = 0; x < kChunkEdge; ++x) {
          int y = kChunkEdge - 1;
          while (y > 0 && ch.get(x, y, z).density <= 0) --y;
          out.push_back({float((cx * kChunkEdge + x) * kStep), float((cz * kChunkEdge + z) * kStep),
                         y * kStep, ch.get(x, y, z).material});
        }
    }
  return out;
}

TEST(DefaultCountry, HasMountainsALakeBedAndCliffs) {
  auto g = defaultGenerator(kLarge, 3);
  std::vector<Column> cols = coarseColumns(*g, kLarge);
  int highest = 0, sandFar = 0, steps = 0;
  for (const Column& c : cols) {
    highest = std::max(highest, c.top);
    sandFar += c.material == id(Material::Sand) && std::hypot(c.x - 620.0f, c.z + 720.0f) < 250.0f;
  }
  // Cliffs: neighbouring samples 16 m apart whose tops differ by 24 m or more.
  for (size_t i = 1; i < cols.size(); ++i)
    steps += cols[i].z == cols[i - 1].z && std::abs(cols[i].top - cols[i - 1].top) >= 24;
  EXPECT_GE(highest, 160) << "mountains";
  EXPECT_GT(sandFar, 100) << "the lake bed's sandy floor north-east of the middle";
  EXPECT_GT(steps, 200) << "cliffs";
}

TEST(DefaultCountry, HasCavesBeyondTheMiddle) {
  auto g = defaultGenerator(kLarge, 3);
  // Air under solid in the columns of a few chunk columns beyond the middle.
  int caveVoxels = 0;
  World w({IVec3(0), IVec3(kChunkEdge)});
  Chunk& ch = *w.chunk({0, 0, 0});
  for (int cz = -40; cz < 40; cz += 4)
    for (int cx = -40; cx < 40; cx += 4) {
      if (std::hypot(cx, cz) < 10) continue;  // the middle has only its own cave
      for (int cy = 0; cy < 4; ++cy) {
        g->generateChunk({cx, cy, cz}, ch);
        for (int z = 0; z < kChunkEdge; z += 2)
          for (int x = 0; x < kChunkEdge; x += 2)
            for (int y = 1; y < kChunkEdge - 1; ++y)
              caveVoxels += ch.get(x, y, z).density <= 0 && ch.get(x, y + 1, z).density > 0;
      }
    }
  EXPECT_GT(caveVoxels, 50);
}

}  // namespace
}  // namespace oe
