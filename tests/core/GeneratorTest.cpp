#include <gtest/gtest.h>

#include <map>

#include "core/voxel/Materials.h"
#include "core/voxel/generators/Generator.h"

namespace oe {
namespace {

std::unique_ptr<World> generate(std::string_view preset, uint32_t seed, IVec3 size,
                                int version = kGeneratorVersion) {
  Box b = presetBounds(preset, size);
  auto w = std::make_unique<World>(b);
  std::string err;
  auto g = makeGenerator(preset, seed, b, &err, version);
  EXPECT_TRUE(g) << err;
  generateWorld(*w, *g);
  return w;
}

TEST(Generators, DeterministicPerSeedAndDifferentAcrossSeeds) {
  for (std::string_view p : presetNames()) {
    IVec3 size = p == "planet" ? IVec3(96) : IVec3(128, 96, 128);
    uint64_t a = generate(p, 7, size)->contentHash();
    uint64_t b = generate(p, 7, size)->contentHash();
    EXPECT_EQ(a, b) << p;
    if (p != "flat") {
      EXPECT_NE(a, generate(p, 8, size)->contentHash()) << p;
    }
  }
}

TEST(Generators, UnknownPresetIsAnError) {
  std::string err;
  EXPECT_FALSE(makeGenerator("volcano", 1, {{0, 0, 0}, {32, 32, 32}}, &err));
  EXPECT_NE(err.find("volcano"), std::string::npos);
}

TEST(Generators, VersionsOutsideThoseMadeAreAnError) {
  std::string err;
  EXPECT_FALSE(makeGenerator("hills", 1, {{0, 0, 0}, {32, 32, 32}}, &err, kGeneratorVersion + 1));
  EXPECT_NE(err.find("version"), std::string::npos);
  EXPECT_FALSE(makeGenerator("hills", 1, {{0, 0, 0}, {32, 32, 32}}, &err, 0));
  auto g = makeGenerator("hills", 1, {{0, 0, 0}, {32, 32, 32}}, &err, 1);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->origin(), (World::Origin{"hills", 1, 1}));
}

// Air voxels of each column deeper than `below` under its topmost solid voxel, and those between
// `from` and `to` under it.
struct CaveAir {
  size_t deep = 0, band = 0;
};
CaveAir caveAir(const World& w, int below, int from, int to) {
  CaveAir out;
  const Box& b = w.bounds();
  for (int z = b.min.z + 1; z < b.max.z; z += 3)
    for (int x = b.min.x + 1; x < b.max.x; x += 3) {
      int top = b.max.y - 1;
      while (top > b.min.y && w.get({x, top, z}).density <= 0) --top;
      for (int y = b.min.y + 5; y < top; ++y) {
        if (w.get({x, y, z}).density > 0) continue;
        int depth = top - y;
        out.deep += depth > below;
        out.band += depth >= from && depth <= to;
      }
    }
  return out;
}

// Version 2 of the hills keeps its caves within 40 voxels under the surface; version 1 ran them
// through the whole ground, and is still made for the files that use it.
TEST(Generators, HillsCavesKeepToABandUnderTheSurfaceFromVersion2) {
  IVec3 size(192, 256, 192);
  auto v1 = generate("hills", 2, size, 1), v2 = generate("hills", 2, size, 2);
  CaveAir a = caveAir(*v1, 41, 3, 30), b = caveAir(*v2, 41, 3, 30);
  EXPECT_GT(a.deep, 1000u);
  EXPECT_EQ(b.deep, 0u);
  EXPECT_GT(b.band, 100u);  // caves are still there, under the surface
  EXPECT_NE(v1->contentHash(), v2->contentHash());
}

TEST(Generators, MinimumFacesStayAirSoTheTerrainIsClosed) {
  auto w = generate("flat", 1, {64, 64, 64});
  const Box& b = w->bounds();
  EXPECT_EQ(w->get({b.min.x, 10, 0}).density, kDensityAir);
  EXPECT_EQ(w->get({0, b.min.y, 0}).density, kDensityAir);
  EXPECT_GT(w->get({0, b.min.y + 1, 0}).density, 0);
}

TEST(Generators, UniformChunksAreCompactAndDenseOnesWithinBudget) {
  auto w = generate("hills", 3, {128, 128, 128});
  World::Stats s = w->stats();
  EXPECT_GT(s.uniformChunks, 0u);
  EXPECT_GT(s.denseChunks, 0u);
  for (size_t i = 0; i < w->chunkCount(); ++i) {
    const Chunk& c = *w->chunk(w->chunkAt(i));
    if (!c.isUniform()) {
      EXPECT_FALSE(c.allEqual()) << "a uniform chunk was left dense";
      EXPECT_LE(double(c.memoryBytes()) / kChunkVoxels, 3.0);
    } else {
      EXPECT_LE(c.memoryBytes(), 32u);
    }
  }
}

class DefaultScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { world_ = generate("default", 1, {256, 128, 256}).release(); }
  static void TearDownTestSuite() { delete world_; }
  static World* world_;
};
World* DefaultScene::world_ = nullptr;

TEST_F(DefaultScene, SurfaceMaterialsFollowSlopeAndHeight) {
  const World& w = *world_;
  std::map<MaterialId, int> top;
  const Box& b = w.bounds();
  for (int z = b.min.z + 1; z < b.max.z; z += 2)
    for (int x = b.min.x + 1; x < b.max.x; x += 2)
      for (int y = b.max.y - 1; y > b.min.y; --y)
        if (w.get({x, y, z}).solid()) {
          top[w.get({x, y, z}).material]++;
          break;
        }
  for (Material m : {Material::Grass, Material::Dirt, Material::Rock, Material::Sand, Material::Snow})
    EXPECT_GT(top[id(m)], 20) << materialName(id(m));
  EXPECT_GT(top[id(Material::Grass)], top[id(Material::Rock)]);  // mostly green
}

TEST_F(DefaultScene, HasCaveAndOverhangWithHeadroom) {
  // Columns with solid above air above solid: overhangs and caves. Count those whose air gap is
  // tall enough to walk in (5+ voxels) and whose roof is thick (cave) or thin (overhang).
  const World& w = *world_;
  const Box& b = w.bounds();
  int caveColumns = 0, overhangColumns = 0;
  for (int z = b.min.z + 1; z < b.max.z; ++z)
    for (int x = b.min.x + 1; x < b.max.x; ++x) {
      int y = b.max.y - 1;
      while (y > b.min.y && !w.get({x, y, z}).solid()) --y;
      int roofTop = y;
      while (y > b.min.y && w.get({x, y, z}).solid()) --y;
      int roof = roofTop - y;
      int gapTop = y;
      while (y > b.min.y && !w.get({x, y, z}).solid()) --y;
      int gap = gapTop - y;
      if (y <= b.min.y + 1 || gap < 5) continue;  // no floor under the gap, or too low
      if (roof >= 8)
        ++caveColumns;
      else
        ++overhangColumns;
    }
  EXPECT_GT(caveColumns, 100);
  EXPECT_GT(overhangColumns, 50);
}

TEST_F(DefaultScene, HasAFlatMeadow) {
  // Somewhere a 30 x 30 area has every column's top surface at the same voxel height.
  const World& w = *world_;
  const Box& b = w.bounds();
  auto topY = [&](int x, int z) {
    for (int y = b.max.y - 1; y > b.min.y; --y)
      if (w.get({x, y, z}).solid()) return y;
    return b.min.y;
  };
  bool found = false;
  for (int z = b.min.z + 16; z < b.max.z - 46 && !found; z += 8)
    for (int x = b.min.x + 16; x < b.max.x - 46 && !found; x += 8) {
      int h = topY(x, z);
      bool flat = true;
      for (int dz = 0; dz < 30 && flat; dz += 3)
        for (int dx = 0; dx < 30 && flat; dx += 3) flat = topY(x + dx, z + dz) == h;
      found = flat;
    }
  EXPECT_TRUE(found);
}

TEST(Generators, PlanetIsRound) {
  auto w = generate("planet", 2, {128, 128, 128});
  EXPECT_TRUE(w->get({0, 0, 0}).solid());
  EXPECT_FALSE(w->get({63, 63, 63}).solid());
  // Solid reaches about the same radius along all six axis directions.
  for (IVec3 d :
       {IVec3(1, 0, 0), IVec3(-1, 0, 0), IVec3(0, 1, 0), IVec3(0, -1, 0), IVec3(0, 0, 1), IVec3(0, 0, -1)}) {
    int r = 0;
    while (r < 64 && w->get(d * r).solid()) ++r;
    EXPECT_GT(r, 30);
    EXPECT_LT(r, 60);
  }
}

}  // namespace
}  // namespace oe
