// Skirts hung from a level-of-detail mesh's border stay inside the solid they hang into.
#include <gtest/gtest.h>

#include "core/mesh/BlockField.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/MeshSkirt.h"

namespace oe {
namespace {

// A slab of rock three voxels thick (y 10 to 12) across one chunk, air all round.
struct Slab {
  Chunk chunk;
  MarchingCubes::Block block{};
  Slab() {
    for (int z = 0; z < kChunkEdge; ++z)
      for (int y = 10; y <= 12; ++y)
        for (int x = 0; x < kChunkEdge; ++x) chunk.set(x, y, z, {kDensitySolid, 1});
    block[1][1][1] = &chunk;
  }
};

// The skirt vertices hung from the slab's top along the x = 0 border, and the least density of
// the field there.
float leastDensityAtSkirtEnds(const Slab& s, const SkirtReach& reach, size_t* count) {
  ChunkMesh mesh;
  MarchingCubes::meshLevelChunk(s.block, {0, 0, 0}, 0, mesh);
  size_t before = mesh.vertices.size();
  SkirtPlane plane{0, 0.0f, -1};
  addSkirts(mesh, &plane, 1, 4.0f, reach);
  BlockField field(s.block, {0, 0, 0}, 0);
  float least = 1e9f;
  *count = 0;
  for (size_t v = before; v < mesh.vertices.size(); ++v) {
    const MeshVertex& m = mesh.vertices[v];
    if (m.normal.y < 0.3f) continue;  // hung from the top, straight down
    least = std::min(least, field.density(m.position));
    ++*count;
  }
  return least;
}

TEST(Skirts, StopInsideRockThinnerThanTheirLength) {
  Slab s;
  BlockField field(s.block, {0, 0, 0}, 0);
  size_t n = 0;
  // Without a reach, the four-voxel skirt pokes out under the slab: the check can fail.
  EXPECT_LT(leastDensityAtSkirtEnds(s, {}, &n), 0.0f);
  ASSERT_GT(n, 10u);
  float least = leastDensityAtSkirtEnds(
      s, [&](glm::vec3 p, glm::vec3 d, float len) { return field.solidReach(p, d, len); }, &n);
  ASSERT_GT(n, 10u);
  EXPECT_GT(least, 0.0f);
}

TEST(Skirts, ReachTheirFullLengthInThickRock) {
  Slab s;
  BlockField field(s.block, {0, 0, 0}, 0);
  EXPECT_FLOAT_EQ(field.solidReach({5.0f, 12.0f, 5.0f}, {0, -1, 0}, 2.0f), 2.0f);
  float thin = field.solidReach({5.0f, 12.0f, 5.0f}, {0, -1, 0}, 8.0f);
  EXPECT_GT(thin, 1.0f);
  EXPECT_LT(thin, 3.0f);
  EXPECT_LT(field.density({5.0f, 30.0f, 5.0f}), 0.0f);
  EXPECT_GT(field.density({5.0f, 11.0f, 5.0f}), 0.0f);
}

}  // namespace
}  // namespace oe
