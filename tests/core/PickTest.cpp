#include <gtest/gtest.h>

#include <random>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "MeshTestUtil.h"
#include "core/mesh/MarchingCubes.h"
#include "core/pick/InstancePick.h"
#include "core/pick/RayShapes.h"
#include "core/pick/TerrainPick.h"
#include "core/voxel/generators/Generator.h"

namespace oe {
namespace {

struct Scene {
  std::unique_ptr<World> world;
  std::unique_ptr<TerrainMesh> mesh;
};

Scene sphereScene(glm::vec3 c, float r, float innerHollow = 0.0f) {
  Scene s;
  s.world = std::make_unique<World>(Box{{-64, -64, -64}, {64, 64, 64}});
  test::fillFromDistance(*s.world, {{-63, -63, -63}, {63, 63, 63}}, [=](glm::vec3 p) {
    float d = glm::length(p - c);
    float solid = r - d;
    return innerHollow > 0 ? std::min(solid, d - innerHollow) : solid;
  });
  s.mesh = std::make_unique<TerrainMesh>(*s.world);
  s.mesh->update(*s.world, MarchingCubes());
  return s;
}

Ray ray(glm::vec3 o, glm::vec3 d) { return {o, glm::normalize(d)}; }

TEST(RayShapes, SphereBoxTriangle) {
  EXPECT_NEAR(*intersectSphere(ray({0, 0, -10}, {0, 0, 1}), {0, 0, 0}, 2.0f), 8.0f, 1e-4f);
  EXPECT_FALSE(intersectSphere(ray({0, 5, -10}, {0, 0, 1}), {0, 0, 0}, 2.0f));
  EXPECT_FALSE(intersectSphere(ray({0, 0, 10}, {0, 0, 1}), {0, 0, 0}, 2.0f));  // behind
  EXPECT_NEAR(*intersectBox(ray({-5, 0.5f, 0.5f}, {1, 0, 0}), {0, 0, 0}, {1, 1, 1}), 5.0f, 1e-5f);
  EXPECT_FALSE(intersectBox(ray({-5, 2, 0.5f}, {1, 0, 0}), {0, 0, 0}, {1, 1, 1}));
  EXPECT_NEAR(*intersectTriangle(ray({0.2f, 0.2f, 5}, {0, 0, -1}), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 5.0f, 1e-5f);
  EXPECT_FALSE(intersectTriangle(ray({0.8f, 0.8f, 5}, {0, 0, -1}), {0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
}

TEST(InstancePick, NearestBoundingShapeAlongTheRay) {
  std::vector<PickBounds> b = {{{-1, 0, -11}, {1, 4, -9}, 0.0f},     // a tree-sized box 10 ahead
                               {{-1, 0, -21}, {1, 4, -19}, 0.0f},    // another one behind it
                               {{4, 0, -6}, {6, 2, -4}, 1.5f}};      // a rock as a sphere, off to the side
  auto hit = pickInstance(b, ray({0, 2, 0}, {0, 0, -1}));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->index, 0u);
  EXPECT_NEAR(hit->distance, 9.0f, 1e-4f);
  hit = pickInstance(b, ray({0, 1, 0}, {5, 0, -5}));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->index, 2u);
  EXPECT_FALSE(pickInstance(b, ray({0, 2, 0}, {0, 0, 1})));
  EXPECT_FALSE(pickInstance(b, ray({0, 2, 0}, {0, 0, -1}), 5.0f));
}

TEST(TerrainPick, HitsAFlatGroundOnBothSidesOfZero) {
  Box b = presetBounds("flat", {128, 64, 128});
  World w(b);
  std::string err;
  generateWorld(w, *makeGenerator("flat", 1, b, &err));
  TerrainMesh m(w);
  m.update(w, MarchingCubes());
  for (glm::vec2 xz : {glm::vec2(-20.3f, -40.7f), glm::vec2(30.5f, 10.25f), glm::vec2(-0.5f, 0.5f), glm::vec2(-33, 31)}) {
    auto hit = pickTerrain(w, m, ray({xz.x, 60, xz.y}, {0, -1, 0}));
    ASSERT_TRUE(hit) << xz.x << "," << xz.y;
    EXPECT_NEAR(hit->position.y, 16.5f, 0.1f);
    EXPECT_NEAR(hit->position.x, xz.x, 1e-4f);
    EXPECT_GT(hit->normal.y, 0.99f);
    EXPECT_NEAR(hit->distance, 60.0f - hit->position.y, 1e-3f);
    EXPECT_EQ(hit->chunk.x, int(std::floor(xz.x)) >> kChunkShift);
  }
  EXPECT_FALSE(pickTerrain(w, m, ray({0, 60, 0}, {0, 1, 0})));             // looking up
  EXPECT_FALSE(pickTerrain(w, m, ray({0, 60, 0}, {0, -1, 0}), 20.0f));    // too short
  EXPECT_FALSE(pickTerrain(w, m, ray({500, 60, 0}, {0, -1, 0})));         // outside the world
  EXPECT_FALSE(pickTerrain(w, m, ray({0, 60, 0}, {NAN, -1, 0})));         // bad input
}

TEST(TerrainPick, SphereFromManyDirectionsAndFromInsideACave) {
  Scene s = sphereScene({0, 0, 0}, 20.0f);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < 50; ++i) {
    glm::vec3 d = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
    glm::vec3 o = -d * 55.0f;
    auto hit = pickTerrain(*s.world, *s.mesh, {o, d});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 35.0f, 0.15f);
    EXPECT_GT(glm::dot(hit->normal, -d), 0.9f);  // out of the solid, towards the viewer
  }
  // A hollow shell: from its centre (inside the cave) every direction hits the inner wall.
  Scene shell = sphereScene({0, 0, 0}, 30.0f, 12.0f);
  for (int i = 0; i < 30; ++i) {
    glm::vec3 d = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
    auto hit = pickTerrain(*shell.world, *shell.mesh, {glm::vec3(0.3f, -0.2f, 0.1f), d});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(glm::length(hit->position), 12.0f, 0.2f);
    EXPECT_LT(glm::dot(hit->normal, d), 0.0f);
  }
}

TEST(TerrainPick, AgreesWithABruteForceSearchOverEveryTriangle) {
  Box b = presetBounds("hills", {128, 96, 128});
  World w(b);
  std::string err;
  generateWorld(w, *makeGenerator("hills", 4, b, &err));
  TerrainMesh m(w);
  m.update(w, MarchingCubes());
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1, 1);
  int hits = 0;
  for (int i = 0; i < 60; ++i) {
    Ray r = ray({u(rng) * 60, 80 + u(rng) * 10, u(rng) * 60}, {u(rng), -1.0f + 0.3f * u(rng), u(rng)});
    float best = INFINITY;
    for (const ChunkMesh& cm : m.meshes())
      for (size_t k = 0; k < cm.indices.size(); k += 3) {
        glm::vec3 a = cm.vertices[cm.indices[k]].position, bb = cm.vertices[cm.indices[k + 1]].position,
                  c = cm.vertices[cm.indices[k + 2]].position;
        if (glm::dot(glm::cross(bb - a, c - a), r.direction) >= 0) continue;
        if (auto t = intersectTriangle(r, a, bb, c)) best = std::min(best, *t);
      }
    auto hit = pickTerrain(w, m, r);
    if (std::isinf(best)) {
      EXPECT_FALSE(hit);
      continue;
    }
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, best, 1e-3f);
    ++hits;
  }
  EXPECT_GT(hits, 25);  // the rest leave the world without meeting the terrain (checked above)
}

TEST(TerrainPick, ThePixelClickedIsThePointHit) {
  Scene s = sphereScene({0, 0, 0}, 20.0f);
  Camera cam = Camera::lookAt({30, 25, 40}, {0, 0, 0}, 60.0f, 16.0f / 9.0f);
  for (glm::vec2 px : {glm::vec2(640, 360), glm::vec2(600, 300), glm::vec2(700, 420)}) {
    auto hit = pickTerrain(*s.world, *s.mesh, cam.rayThroughPixel(px.x, px.y, 1280, 720));
    ASSERT_TRUE(hit);
    glm::vec4 c = cam.viewProjection() * glm::vec4(hit->position, 1.0f);
    EXPECT_NEAR((c.x / c.w * 0.5f + 0.5f) * 1280.0f - 0.5f, px.x, 0.01f);
    EXPECT_NEAR((c.y / c.w * 0.5f + 0.5f) * 720.0f - 0.5f, px.y, 0.01f);
  }
}

}  // namespace
}  // namespace oe
