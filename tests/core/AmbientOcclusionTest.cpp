// Ambient occlusion of the terrain's vertices (AmbientOcclusion, through Marching Cubes): open
// ground reads open, a tunnel's depths and a narrow trench's floor read dark, edits update it
// beyond the mesh apron, and each chunk's solid counts follow its writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>

#include "MeshTestUtil.h"
#include "core/mesh/AmbientOcclusion.h"
#include "core/mesh/MarchingCubes.h"

namespace oe {
namespace {

constexpr float kGround = 40.0f;

// Ground at y = 40 over a 128 x 96 x 128 world; shape(p) may add to or cut from it.
struct Terrain {
  explicit Terrain(const std::function<float(glm::vec3, float)>& shape = nullptr)
      : world(Box{{0, 0, 0}, {128, 96, 128}}) {
    test::fillFromDistance(world, world.bounds(), [&](glm::vec3 p) {
      float ground = kGround - p.y;
      return shape ? shape(p, ground) : ground;
    });
    mesh = std::make_unique<TerrainMesh>(world);
    mesh->update(world, MarchingCubes());
  }
  // Mean ambient (0..1) of the vertices within radius of p.
  float ambientNear(glm::vec3 p, float radius) const {
    double sum = 0;
    int n = 0;
    for (const ChunkMesh& m : mesh->meshes())
      for (const MeshVertex& v : m.vertices)
        if (glm::distance(v.position, p) < radius) sum += v.ambient / 255.0, ++n;
    EXPECT_GT(n, 0) << "no vertex near the point";
    return n ? float(sum / n) : 0.0f;
  }
  World world;
  std::unique_ptr<TerrainMesh> mesh;
};

float boxDistance(glm::vec3 p, glm::vec3 lo, glm::vec3 hi) {  // positive inside
  glm::vec3 c = 0.5f * (lo + hi), h = 0.5f * (hi - lo);
  glm::vec3 q = glm::abs(p - c) - h;
  float outside = glm::length(glm::max(q, glm::vec3(0.0f)));
  return -(outside + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0f));
}

TEST(AmbientOcclusion, FlatOpenGroundReadsFullyOpen) {
  Terrain t;
  size_t n = 0;
  for (const ChunkMesh& m : t.mesh->meshes())
    for (const MeshVertex& v : m.vertices) {
      // The world's sides are air (outside it): stay away from them.
      if (v.position.x < 24 || v.position.x > 104 || v.position.z < 24 || v.position.z > 104) continue;
      EXPECT_EQ(v.ambient, 255) << v.position.x << ", " << v.position.y << ", " << v.position.z;
      ++n;
    }
  EXPECT_GT(n, 5000u);
}

TEST(AmbientOcclusion, ATunnelDarkensWithDepthAndAHilltopStaysOpen) {
  // A dome of radius 30 with a tunnel of radius 5 from its side (x = 34) to its middle (x = 64).
  Terrain t([](glm::vec3 p, float ground) {
    float dome = 30.0f - glm::distance(p, glm::vec3(64, kGround, 64));
    float solid = std::max(ground, dome);
    glm::vec3 axisPoint(std::clamp(p.x, 20.0f, 64.0f), kGround + 5.0f, 64.0f);
    return std::min(solid, glm::distance(p, axisPoint) - 5.0f);
  });
  float mouth = t.ambientNear({38, kGround + 0.5f, 64}, 3.0f);
  float deep = t.ambientNear({62, kGround + 0.5f, 64}, 3.0f);
  float endWall = t.ambientNear({69, kGround + 5.0f, 64}, 3.0f);
  float top = t.ambientNear({64, kGround + 30.0f, 64}, 3.0f);
  SCOPED_TRACE(::testing::Message() << "mouth " << mouth << ", deep " << deep << ", end " << endWall
                                    << ", top " << top);
  EXPECT_LT(deep, 0.3f);
  EXPECT_LT(endWall, 0.3f);
  EXPECT_GT(mouth, deep + 0.2f) << "darker the deeper in";
  EXPECT_GT(top, 0.99f);
}

TEST(AmbientOcclusion, ANarrowTrenchFloorIsDarkAndTheGroundAwayFromItOpen) {
  // 3 voxels wide, 12 deep, along z.
  Terrain t([](glm::vec3 p, float ground) {
    return std::min(ground,
                    -boxDistance(p, {62.5f, kGround - 12.0f, 20.0f}, {65.5f, kGround + 10.0f, 108.0f}));
  });
  float floor = t.ambientNear({64, kGround - 12.0f, 64}, 2.0f);
  float away = t.ambientNear({96, kGround, 64}, 3.0f);
  EXPECT_LT(floor, 0.35f);
  EXPECT_GT(away, 0.99f);
}

TEST(AmbientOcclusion, AnEditBeyondTheMeshApronRemakesTheOcclusionOfTheChunksItReaches) {
  Terrain t;
  // A wall 24 voxels high beside the chunk whose ground we watch (x < 64), beyond what its
  // Marching Cubes reads (x <= 65).
  glm::vec3 watched(62.0f, kGround, 48.0f);
  ASSERT_GT(t.ambientNear(watched, 1.5f), 0.99f);
  Box wall{{67, 40, 32}, {79, 64, 64}};
  test::fillFromDistance(t.world, wall, [&](glm::vec3 p) {
    return boxDistance(p, {66.5f, 30, 31.5f}, {78.5f, 63.5f, 64.5f});
  });
  ChunkCoord c = chunkOf(IVec3(watched));
  EXPECT_TRUE(t.world.isDirty(c)) << "the wall lies within the occlusion's reach of the chunk";
  t.mesh->update(t.world, MarchingCubes());
  EXPECT_LT(t.ambientNear(watched, 1.5f), 0.9f) << "the ground near the new wall reads less open";
}

TEST(AmbientOcclusion, MeshingWithoutItLeavesEveryVertexOpen) {
  World w(Box{{0, 0, 0}, {64, 64, 64}});
  test::fillFromDistance(w, w.bounds(), [](glm::vec3 p) { return 20.0f - glm::distance(p, glm::vec3(32)); });
  ChunkMesh with, without;
  ChunkCoord c{0, 0, 0};
  MarchingCubes().meshChunk(w, c, with);
  MarchingCubes(false).meshChunk(w, c, without);
  ASSERT_EQ(with.vertices.size(), without.vertices.size());
  ASSERT_GT(with.vertices.size(), 0u);
  for (const MeshVertex& v : without.vertices) EXPECT_EQ(v.ambient, 255);
  for (size_t i = 0; i < with.vertices.size(); ++i)
    EXPECT_EQ(with.vertices[i].position, without.vertices[i].position) << "the surface is the same";
}

TEST(ChunkSolidCounts, MatchACountOfEveryVoxel) {
  Chunk ch;
  uint32_t r = 12345;
  for (int z = 0; z < kChunkEdge; ++z)
    for (int y = 0; y < kChunkEdge; ++y)
      for (int x = 0; x < kChunkEdge; ++x) {
        r = r * 1664525u + 1013904223u;
        // Solid more often low in the chunk, and the iso value itself (air) now and then.
        int d = int(r >> 24) - 128 + 4 * (16 - y);
        ch.set(x, y, z, {int8_t(std::clamp(d, -127, 127)), 0});
      }
  const SolidCounts* c = ch.solidCounts();
  ASSERT_NE(c, nullptr);
  for (int bz = 0; bz < kSolidBlocks; ++bz)
    for (int by = 0; by < kSolidBlocks; ++by)
      for (int bx = 0; bx < kSolidBlocks; ++bx) {
        int n = 0;
        for (int z = 0; z < kSolidBlockEdge; ++z)
          for (int y = 0; y < kSolidBlockEdge; ++y)
            for (int x = 0; x < kSolidBlockEdge; ++x)
              n += ch.get(bx * kSolidBlockEdge + x, by * kSolidBlockEdge + y, bz * kSolidBlockEdge + z)
                       .solid();
        EXPECT_EQ(c->block[bx + kSolidBlocks * (by + kSolidBlocks * bz)], n)
            << bx << ", " << by << ", " << bz;
      }
}

TEST(ChunkSolidCounts, ReadersAtOnceGetTheSameCounts) {
  Chunk ch;
  for (int i = 0; i < kChunkEdge; ++i) ch.set(i, i, i, {kDensitySolid, 0});
  std::vector<const SolidCounts*> seen(4);
  std::vector<std::thread> readers;
  for (size_t t = 0; t < seen.size(); ++t) readers.emplace_back([&, t] { seen[t] = ch.solidCounts(); });
  for (std::thread& t : readers) t.join();
  for (const SolidCounts* s : seen) {
    ASSERT_EQ(s, seen[0]);
    EXPECT_EQ(s->block[0], kSolidBlockEdge) << "the diagonal's first 8 voxels";
  }
}

TEST(ChunkSolidCounts, CountEachBlockAndFollowWrites) {
  Chunk ch;
  EXPECT_EQ(ch.solidCounts(), nullptr) << "uniform: no counts";
  ch.set(1, 2, 3, {kDensitySolid, 0});
  ch.set(9, 2, 3, {kDensitySolid, 0});
  const SolidCounts* c = ch.solidCounts();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->block[0], 1);
  EXPECT_EQ(c->block[1], 1);
  EXPECT_EQ(ch.solidCounts(), c) << "kept";
  ch.set(2, 2, 3, {kDensitySolid, 0});
  EXPECT_EQ(ch.solidCounts()->block[0], 2) << "a write drops the counts";
  int8_t* d = ch.mutableDensities();
  d[localIndex(31, 31, 31)] = kDensitySolid;
  EXPECT_EQ(ch.solidCounts()->block[kSolidBlocks * kSolidBlocks * kSolidBlocks - 1], 1);
  Chunk moved(std::move(ch));
  EXPECT_EQ(moved.solidCounts()->block[0], 2);
  moved.fill(kAirVoxel);
  EXPECT_EQ(moved.solidCounts(), nullptr);
}

}  // namespace
}  // namespace oe
