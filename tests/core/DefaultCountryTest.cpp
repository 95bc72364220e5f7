// The default preset from version 3 on a world wider than 256: the hand-made middle as the 256 m
// world has it, in country kilometres across (mountains, a lake bed, cliffs, caves).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include <glm/common.hpp>
#include <glm/vec2.hpp>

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

// Files of versions 1 and 2 hold only their edited chunks: the rest must come back as the builds
// before version 3 made them. Their content hashes, whole and at level 2, recorded from such a
// build (a generator probe in a file checks the same, on fewer chunks).
TEST(DefaultCountry, VersionsOneAndTwoAreAsTheBuildsBeforeVersion3MadeThem) {
  struct Recorded {
    IVec3 size;
    uint64_t whole, level2;
  };
  for (Recorded r : {Recorded{kSmall, 0x79ca93d82cf89aa5ull, 0xc481f4cbaa548965ull},
                     Recorded{{512, 128, 512}, 0xbbe1b0cbfe07d0faull, 0x51425139348e27c8ull}})
    for (int version = 1; version <= 2; ++version) {
      auto g = defaultGenerator(r.size, version);
      World w(presetBounds("default", r.size));
      generateWorld(w, *g);
      EXPECT_EQ(w.contentHash(), r.whole) << r.size.x << " version " << version;
      uint64_t level2 = 0;  // the four level-2 chunks about the middle, bottom row
      for (int cz = -1; cz <= 0; ++cz)
        for (int cx = -1; cx <= 0; ++cx) level2 = level2 * 1000003u ^ chunkHash(*g, {cx, 0, cz}, 2);
      EXPECT_EQ(level2, r.level2) << r.size.x << " version " << version;
    }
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

// The surface height and material of every column sampled every 2^level voxels, the world's
// whole height in one level chunk (level 3 and up).
struct Column {
  float x, z;
  int top;
  MaterialId material;
};
std::vector<Column> coarseColumns(const Generator& g, IVec3 size, int level) {
  const int step = 1 << level, span = kChunkEdge * step;
  Box b = presetBounds("default", size);
  std::vector<Column> out;
  World w({IVec3(0), IVec3(kChunkEdge)});
  Chunk& ch = *w.chunk({0, 0, 0});
  for (int cz = b.min.z / span; cz < b.max.z / span; ++cz)
    for (int cx = b.min.x / span; cx < b.max.x / span; ++cx) {
      g.generateLevelChunk({cx, 0, cz}, level, ch);
      for (int z = 0; z < kChunkEdge; ++z)
        for (int x = 0; x < kChunkEdge; ++x) {
          int y = kChunkEdge - 1;
          while (y > 0 && ch.get(x, y, z).density <= 0) --y;
          out.push_back({float((cx * kChunkEdge + x) * step), float((cz * kChunkEdge + z) * step), y * step,
                         ch.get(x, y, z).material});
        }
    }
  return out;
}

TEST(DefaultCountry, HasMountainsALakeBedAndCliffs) {
  auto g = defaultGenerator(kLarge, 3);
  std::vector<Column> cols = coarseColumns(*g, kLarge, 3);
  int highest = 0, sandFar = 0, cliffs = 0;
  for (const Column& c : cols) {
    highest = std::max(highest, c.top);
    sandFar += c.material == id(Material::Sand) && std::hypot(c.x - 620.0f, c.z + 720.0f) < 250.0f;
  }
  // Cliffs: in the lowland (both tops under 90 m, below the mountains), neighbours 8 m apart whose
  // tops differ by 20 m or more. The lowland's hills and valleys rise a metre or two in 8 m.
  for (size_t i = 1; i < cols.size(); ++i)
    cliffs += cols[i].z == cols[i - 1].z && cols[i].top < 90 && cols[i - 1].top < 90 &&
              std::abs(cols[i].top - cols[i - 1].top) >= 20;
  EXPECT_GE(highest, 160) << "mountains";
  EXPECT_GT(sandFar, 400) << "the lake bed's sandy floor north-east of the middle";
  EXPECT_GT(cliffs, 200) << "cliffs";
}

// Where a voxel lies well inside the solid or the air (its density saturated), every level that
// shows 3D features agrees with level 0 about which it is: a tunnel never shows at one level and
// not at another.
TEST(DefaultCountry, LevelsOneAndTwoAgreeWithLevelZeroAwayFromTheSurface) {
  auto g = defaultGenerator(kLarge, 3);
  World w({IVec3(0), IVec3(kChunkEdge)});
  Chunk& coarse = *w.chunk({0, 0, 0});
  size_t compared = 0, disagree = 0;
  // The south-west corners of four level 2 chunks (128 m) in the country, the world's whole height:
  // the first three have tunnels that reach into chunks above the caves' ceiling at some level.
  for (glm::ivec2 c : {glm::ivec2(-13, -4), glm::ivec2(-10, 5), glm::ivec2(-16, 14), glm::ivec2(4, -9)})
    for (int level = 1; level <= 2; ++level)
      for (int row = 0; row < kLarge.y / (kChunkEdge << level); ++row) {
        const int step = 1 << level;
        ChunkCoord lc{c.x * 4 / step, row, c.y * 4 / step};
        g->generateLevelChunk(lc, level, coarse);
        std::map<std::tuple<int, int, int>, Chunk> fine;
        for (int z = 0; z < kChunkEdge; z += 2)
          for (int y = 0; y < kChunkEdge; ++y)
            for (int x = 0; x < kChunkEdge; x += 2) {
              IVec3 p = (lc.origin() + IVec3(x, y, z)) * step;
              if (p.y >= kLarge.y) continue;
              ChunkCoord fc = chunkOf(p);
              auto [it, made] = fine.try_emplace({fc.x, fc.y, fc.z});
              if (made) g->generateChunk(fc, it->second);
              IVec3 l = localOf(p);
              int8_t d0 = it->second.get(l.x, l.y, l.z).density;
              if (d0 != kDensitySolid && d0 != kDensityAir) continue;
              ++compared;
              disagree += (coarse.get(x, y, z).density > 0) != (d0 > 0);
            }
      }
  EXPECT_GT(compared, 100000u);
  EXPECT_EQ(disagree, 0u);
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
