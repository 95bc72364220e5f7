#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include <glm/geometric.hpp>

#include "AllocationCounter.h"
#include "MeshTestUtil.h"
#include "core/mesh/MarchingCubes.h"

namespace oe {
namespace {

using test::WeldedMesh;

constexpr float kPi = std::numbers::pi_v<float>;

struct Shape {
  const char* name;
  glm::vec3 centre;
  std::function<float(glm::vec3)> dist;
  float area;
  std::function<glm::vec3(glm::vec3)> outward;  // direction out of the solid at a surface point
};

Shape sphere() {
  glm::vec3 c(0.0f);  // the corner shared by eight chunks
  float r = 20.0f;
  return {"sphere", c, [=](glm::vec3 p) { return r - glm::length(p - c); }, 4 * kPi * r * r,
          [=](glm::vec3 p) { return glm::normalize(p - c); }};
}

Shape torus() {
  glm::vec3 c(32.0f, 0.0f, -32.0f);  // centred on a chunk corner, so it crosses many chunk borders
  float R = 20.0f, r = 8.0f;
  auto ring = [=](glm::vec3 p) {
    glm::vec3 q = p - c;
    glm::vec3 radial = glm::normalize(glm::vec3(q.x, 0.0f, q.z));
    return c + R * radial;
  };
  return {"torus", c, [=](glm::vec3 p) { return r - glm::length(p - ring(p)); }, 4 * kPi * kPi * R * r,
          [=](glm::vec3 p) { return glm::normalize(p - ring(p)); }};
}

class McShapes : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    shape_ = GetParam() == 0 ? sphere() : torus();
    world_ = std::make_unique<World>(Box{{-64, -64, -64}, {64, 64, 64}});
    test::fillFromDistance(*world_, {{-63, -63, -63}, {63, 63, 63}}, shape_.dist);
    mesh_ = std::make_unique<TerrainMesh>(*world_);
    mesh_->update(*world_, MarchingCubes());
    welded_ = test::weld(*mesh_);
  }
  Shape shape_;
  std::unique_ptr<World> world_;
  std::unique_ptr<TerrainMesh> mesh_;
  WeldedMesh welded_;
};

TEST_P(McShapes, SpansSeveralChunks) {
  int chunksWithTriangles = 0;
  for (const ChunkMesh& m : mesh_->meshes()) chunksWithTriangles += m.empty() ? 0 : 1;
  EXPECT_GE(chunksWithTriangles, 8);
}

TEST_P(McShapes, IsWatertightAndConsistentlyOriented) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  const auto& ix = welded_.indices;
  ASSERT_GT(ix.size(), 0u);
  for (size_t t = 0; t < ix.size(); t += 3)
    for (int k = 0; k < 3; ++k) directed[{ix[t + size_t(k)], ix[t + size_t((k + 1) % 3)]}]++;
  size_t bad = 0;
  for (auto [e, n] : directed) {
    // Every edge is shared by exactly two triangles, which traverse it in opposite directions.
    if (n != 1 || directed.count({e.second, e.first}) != 1 || directed.at({e.second, e.first}) != 1) ++bad;
  }
  EXPECT_EQ(bad, 0u);
}

TEST_P(McShapes, NormalsPointOutOfTheSolid) {
  const auto& P = welded_.positions;
  const auto& ix = welded_.indices;
  size_t inwardTriangles = 0, inwardNormals = 0;
  for (size_t t = 0; t < ix.size(); t += 3) {
    glm::vec3 a = P[ix[t]], b = P[ix[t + 1]], c = P[ix[t + 2]];
    glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) < 1e-6f) continue;  // zero-area triangles have no direction
    if (glm::dot(n, shape_.outward((a + b + c) / 3.0f)) <= 0.0f) ++inwardTriangles;
  }
  for (size_t i = 0; i < P.size(); ++i)
    if (glm::dot(welded_.normals[i], shape_.outward(P[i])) < 0.9f) ++inwardNormals;
  EXPECT_EQ(inwardTriangles, 0u);
  EXPECT_EQ(inwardNormals, 0u);
}

TEST_P(McShapes, AreaWithinOnePercentOfAnalytic) {
  const auto& P = welded_.positions;
  const auto& ix = welded_.indices;
  double area = 0;
  for (size_t t = 0; t < ix.size(); t += 3)
    area += 0.5 * glm::length(glm::cross(P[ix[t + 1]] - P[ix[t]], P[ix[t + 2]] - P[ix[t]]));
  EXPECT_NEAR(area / shape_.area, 1.0, 0.01)
      << shape_.name << " area " << area << " analytic " << shape_.area;
}

TEST_P(McShapes, BorderVerticesOfNeighbouringChunksAreIdentical) {
  // For each chunk border plane, the vertices lying on it must be the same (position, normal and
  // ambient occlusion, bit for bit) in the two chunks that share it.
  World& w = *world_;
  size_t compared = 0;
  for (size_t i = 0; i < w.chunkCount(); ++i) {
    ChunkCoord c = w.chunkAt(i);
    for (int axis = 0; axis < 3; ++axis) {
      ChunkCoord n = c;
      (axis == 0 ? n.x : axis == 1 ? n.y : n.z) += 1;
      if (!w.containsChunk(n)) continue;
      float plane = float(n.origin()[axis]);
      auto onPlane = [&](const ChunkMesh& m) {
        std::set<std::array<float, 7>> s;
        for (const MeshVertex& v : m.vertices)
          if (v.position[axis] == plane)
            s.insert({v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z,
                      float(v.ambient)});
        return s;
      };
      auto a = onPlane(mesh_->mesh(w, c)), b = onPlane(mesh_->mesh(w, n));
      EXPECT_EQ(a, b) << "chunks " << c.x << "," << c.y << "," << c.z << " axis " << axis;
      compared += a.size();
    }
  }
  EXPECT_GT(compared, 50u);
}

TEST_P(McShapes, OneVertexPerCrossedEdgeWithinAChunk) {
  for (const ChunkMesh& m : mesh_->meshes()) {
    std::set<std::array<float, 3>> seen;
    for (const MeshVertex& v : m.vertices)
      EXPECT_TRUE(seen.insert({v.position.x, v.position.y, v.position.z}).second);
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, McShapes, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return std::string(p.param == 0 ? "Sphere" : "Torus");
                         });

TEST(MarchingCubes, MaterialComesFromTheSolidSide) {
  World w({{0, 0, 0}, {32, 32, 32}});
  test::fillFromDistance(
      w, {{1, 1, 1}, {31, 31, 31}}, [](glm::vec3 p) { return 8.0f - glm::length(p - glm::vec3(16)); }, 7);
  ChunkMesh m;
  MarchingCubes().meshChunk(w, {0, 0, 0}, m);
  ASSERT_FALSE(m.empty());
  for (const MeshVertex& v : m.vertices) EXPECT_EQ(v.material, 7u);
}

TEST(MarchingCubes, UniformNeighbourhoodGivesNoTriangles) {
  World w({{0, 0, 0}, {96, 96, 96}});
  for (size_t i = 0; i < w.chunkCount(); ++i) w.chunk(w.chunkAt(i))->fill({kDensitySolid, 1});
  ChunkMesh m;
  MarchingCubes().meshChunk(w, {1, 1, 1}, m);  // surrounded by solid on all sides
  EXPECT_TRUE(m.empty());
  MarchingCubes().meshChunk(w, {2, 2, 2}, m);  // at the world's edge: air beyond gives a wall
  EXPECT_FALSE(m.empty());
}

TEST(MarchingCubes, RemeshingAllocatesNothingInSteadyState) {
  World w({{-32, -32, -32}, {32, 32, 32}});
  test::fillFromDistance(w, {{-31, -31, -31}, {31, 31, 31}},
                         [](glm::vec3 p) { return 12.0f - glm::length(p); });
  ChunkMesh m;
  MarchingCubes mc;
  mc.meshChunk(w, {0, 0, 0}, m);  // warm up: scratch and output buffers reach their size
  size_t tris = m.triangleCount();
  ASSERT_GT(tris, 0u);
  test::startCountingAllocations();
  for (int i = 0; i < 5; ++i) mc.meshChunk(w, {0, 0, 0}, m);
  EXPECT_EQ(test::stopCountingAllocations(), 0u);
  EXPECT_EQ(m.triangleCount(), tris);
}

}  // namespace
}  // namespace oe
