// Placed models drawn by the renderer (lavapipe, validation on): trees and a stag appear where
// they stand, distant trees as impostors, grass as billboards; nothing else in the image moves.
#include <cstdio>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "DefaultScene.h"
#include "core/mesh/MarchingCubes.h"
#include "core/scene/GroundProbe.h"
#include "core/scene/Placement.h"
#include "core/voxel/generators/Generator.h"
#include "render/Renderer.h"
#include "render/vk/OffscreenTarget.h"
#include "render/vk/VulkanContext.h"

namespace oe {
namespace {

constexpr VkExtent2D kSize{320, 200};

struct Scene {
  std::unique_ptr<World> world;
  Catalog catalog = Catalog::builtIn();
  InstanceSet instances;
  UndoStack undo;
  SceneRefs refs() { return {*world, instances, catalog, undo}; }
  glm::vec3 ground(float x, float z) {
    auto g = probeGround(*world, x, z, 40.0f, 0.0f, 100.0f);
    EXPECT_TRUE(g) << x << ", " << z;
    return g ? g->point : glm::vec3(x, 0.0f, z);
  }
};

// Pixel of a world point, or (-1, -1) behind the camera.
glm::vec2 project(const Camera& cam, glm::vec3 p) {
  glm::vec4 c = cam.viewProjection() * glm::vec4(p, 1.0f);
  if (c.w <= 0) return {-1, -1};
  return {(c.x / c.w * 0.5f + 0.5f) * float(kSize.width), (c.y / c.w * 0.5f + 0.5f) * float(kSize.height)};
}

// Pixels that differ by more than 30 (sum over RGB) between two images.
std::vector<uint8_t> diffMask(const Image8& a, const Image8& b) {
  std::vector<uint8_t> m(size_t(a.width) * size_t(a.height));
  for (size_t i = 0; i < m.size(); ++i) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d += std::abs(int(a.pixels[i * 4 + size_t(c)]) - int(b.pixels[i * 4 + size_t(c)]));
    m[i] = d > 30;
  }
  return m;
}

size_t countIn(const std::vector<uint8_t>& m, int x0, int y0, int x1, int y1) {
  size_t n = 0;
  for (int y = std::max(0, y0); y < std::min(int(kSize.height), y1); ++y)
    for (int x = std::max(0, x0); x < std::min(int(kSize.width), x1); ++x)
      n += m[size_t(y) * kSize.width + size_t(x)];
  return n;
}

// Run through the graphics pipeline (false) and the compute rasteriser (true): the same checks hold.
class ModelRender : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    vk::ContextOptions o;
    o.validation = true;
    auto c = vk::VulkanContext::create(o);
    ASSERT_TRUE(c) << c.error();
    ctx_ = std::move(c.value());
    ASSERT_TRUE(!GetParam() || ctx_->computeRasterSupported())
        << "the compute rasteriser needs buffer device addresses";
    Box b = presetBounds("flat", {256, 64, 256});
    scene_.world = std::make_unique<World>(b);
    std::string err;
    generateWorld(*scene_.world, *makeGenerator("flat", 1, b, &err));
    mesh_ = std::make_unique<TerrainMesh>(*scene_.world);
    changed_ = mesh_->update(*scene_.world, MarchingCubes());
  }
  void TearDown() override { test::releaseExpectingNoValidationMessages(ctx_); }
  // Renders the scene's instances (or none) from `cam`; with `work`, through the compute
  // rasteriser, counting what it did.
  Image8 render(const Camera& cam, bool withInstances, render::FrameStats* stats = nullptr,
                render::ComputeRaster::WorkCounts* work = nullptr) {
    render::RendererOptions o = render::RendererOptions::forDevice(*ctx_);
    o.raster = GetParam() ? render::RasterPath::Compute : render::RasterPath::Pipeline;
    if (GetParam()) o.msaa = VK_SAMPLE_COUNT_1_BIT;
    o.reuseUnchangedFrames = !work;  // the work is counted in frames drawn
    render::Renderer r(*ctx_, o);
    r.updateChunks(*scene_.world, *mesh_, changed_);
    ModelLibrary lib(scene_.catalog, {});
    if (withInstances) {
      std::set<uint32_t> types;
      for (const Instance& i : scene_.instances.all()) types.insert(i.type);
      r.updateInstances(scene_.instances, lib, types);
    }
    render::OffscreenTarget target(*ctx_, kSize);
    render::FrameParams p;
    p.camera = cam;
    p.camera.aspect = float(kSize.width) / float(kSize.height);
    if (work) {
      // The counts of a frame are known two frames later.
      EXPECT_TRUE(r.computeRaster());
      if (!r.computeRaster()) return {};
      r.computeRaster()->countWork(true);
      for (int i = 0; i < 2; ++i) EXPECT_TRUE(r.render(p, target));
    }
    EXPECT_TRUE(r.render(p, target));
    if (work) *work = r.computeRaster()->lastWork();
    if (stats) *stats = r.lastFrame();
    return target.readPixels();
  }
  std::unique_ptr<vk::VulkanContext> ctx_;
  Scene scene_;
  std::unique_ptr<TerrainMesh> mesh_;
  std::vector<ChunkCoord> changed_;
};

TEST_P(ModelRender, TreeAndStagSilhouettesAppearWhereTheyWerePlaced) {
  glm::vec3 tree = scene_.ground(-28, -8), stag = scene_.ground(12, -2);
  Camera cam = Camera::lookAt(scene_.ground(-8, 32) + glm::vec3(0, 6, 0),
                              scene_.ground(-8, -6) + glm::vec3(0, 4, 0), 60.0f, 1.6f);
  ASSERT_TRUE(
      placeModel(scene_.refs(), {*scene_.catalog.indexOf("broadleaf"), tree, {0, 1, 0}, {0, 0, -1}, 1}));
  ASSERT_TRUE(placeModel(scene_.refs(), {*scene_.catalog.indexOf("stag"), stag, {0, 1, 0}, {1, 0, 0}, 2}));
  render::FrameStats stats;
  Image8 bare = render(cam, false), with = render(cam, true, &stats);
  EXPECT_EQ(stats.instancesDrawn, 2u);
  EXPECT_GE(stats.modelDrawCalls, 3u);  // trunk, leaves, stag
  auto m = diffMask(bare, with);
  glm::vec2 treeBase = project(cam, tree), treeTop = project(cam, tree + glm::vec3(0, 8, 0));
  glm::vec2 stagBase = project(cam, stag), stagTop = project(cam, stag + glm::vec3(0, 1.8f, 0));
  ASSERT_GT(treeBase.x, 0);
  ASSERT_GT(stagBase.x, 0);
  // The tree: a tall shape standing on its base point, its crown above.
  int treeW = int((treeBase.y - treeTop.y) * 0.5f);
  size_t trunk = countIn(m, int(treeBase.x) - 4, int(treeBase.y) - 12, int(treeBase.x) + 5, int(treeBase.y));
  size_t crown =
      countIn(m, int(treeTop.x) - treeW, int(treeTop.y), int(treeTop.x) + treeW, int(treeTop.y) + treeW);
  EXPECT_GT(trunk, 15u);
  EXPECT_GT(crown, size_t(treeW * treeW) / 2);
  // The stag: pixels from its hooves to its antlers, less tall than the tree.
  int stagH = int(stagBase.y - stagTop.y);
  size_t body =
      countIn(m, int(stagBase.x) - stagH, int(stagTop.y), int(stagBase.x) + stagH, int(stagBase.y) + 1);
  EXPECT_GT(body, size_t(stagH * stagH) / 4);
  // Above the stag's antlers and away from the tree, nothing changed.
  EXPECT_EQ(countIn(m, int(stagBase.x) - stagH, int(stagTop.y) - 3 * stagH, int(stagBase.x) + stagH,
                    int(stagTop.y) - stagH),
            0u);
  EXPECT_EQ(countIn(m, 0, 0, 20, int(kSize.height)), 0u);
}

TEST_P(ModelRender, DistantTreesAreImpostorsAndGrassIsBillboards) {
  // A row of trees far away, grass near by.
  for (int k = 0; k < 6; ++k)
    ASSERT_TRUE(placeModel(scene_.refs(), {*scene_.catalog.indexOf("conifer"),
                                           scene_.ground(-68.0f + 25.0f * float(k), -40),
                                           {0, 1, 0},
                                           {0, 0, -1},
                                           uint32_t(k)}));
  ScatterParams p;
  p.type = *scene_.catalog.indexOf("grass");
  p.centre = scene_.ground(0, 97);
  p.radius = 12;
  p.density = 1.0f;
  ASSERT_TRUE(scatter(scene_.refs(), p));
  Camera cam = Camera::lookAt(scene_.ground(0, 112) + glm::vec3(0, 5, 0),
                              scene_.ground(0, -40) + glm::vec3(0, 6, 0), 60.0f, 1.6f);
  render::FrameStats stats;
  Image8 bare = render(cam, false), with = render(cam, true, &stats);
  EXPECT_EQ(stats.impostorsDrawn, 6u);
  EXPECT_EQ(stats.instancesDrawn, 0u);
  EXPECT_GT(stats.billboardsDrawn, 100u);
  auto m = diffMask(bare, with);
  for (int k = 0; k < 6; ++k) {
    glm::vec3 base = scene_.ground(-68.0f + 25.0f * float(k), -40);
    glm::vec2 b = project(cam, base), t = project(cam, base + glm::vec3(0, 10, 0));
    EXPECT_GT(countIn(m, int(b.x) - 3, int(t.y), int(b.x) + 4, int(b.y)), 6u) << "tree " << k;
  }
  glm::vec2 g = project(cam, p.centre);
  EXPECT_GT(countIn(m, 0, int(g.y) - 10, int(kSize.width), int(kSize.height)), 500u);  // the grass in front
}

TEST_P(ModelRender, ANearTreeFillsTheView) {
  // Three metres from the trunk, looking into the crown: its triangles are large (the compute
  // rasteriser draws them as tiles, thousands of them) and some cross the near plane.
  glm::vec3 tree = scene_.ground(0, 0);
  ASSERT_TRUE(
      placeModel(scene_.refs(), {*scene_.catalog.indexOf("broadleaf"), tree, {0, 1, 0}, {0, 0, -1}, 3}));
  Camera cam = Camera::lookAt(tree + glm::vec3(0, 2.5f, 3.0f), tree + glm::vec3(0, 4.5f, 0), 70.0f, 1.6f);
  Image8 bare = render(cam, false), with = render(cam, true);
  auto m = diffMask(bare, with);
  size_t changed = countIn(m, 0, 0, int(kSize.width), int(kSize.height));
  EXPECT_GT(changed, size_t(kSize.width * kSize.height) / 2);
}

TEST_P(ModelRender, TreesBehindAWallChangeNothingAndTheirClustersAreSkipped) {
  // A wall of terrain 5 m in front of the eye, 6 m high; a row of trees 20 to 30 m behind it, at
  // the middle level (simplified meshes), which the wall hides whole.
  glm::vec3 g = scene_.ground(0, 0);
  for (int x = -40; x <= 40; ++x)
    for (int z = -9; z <= -6; ++z)
      for (int y = int(g.y) - 2; y <= int(g.y) + 6; ++y) scene_.world->set({x, y, z}, {kDensitySolid, 0});
  changed_ = mesh_->update(*scene_.world, MarchingCubes());
  for (int k = 0; k < 8; ++k)
    ASSERT_TRUE(placeModel(scene_.refs(), {*scene_.catalog.indexOf(k % 2 ? "broadleaf" : "conifer"),
                                           scene_.ground(-14.0f + 4.0f * float(k), -28.0f - float(k % 3)),
                                           {0, 1, 0},
                                           {0, 0, -1},
                                           uint32_t(k)}));
  Camera cam = Camera::lookAt(g + glm::vec3(0, 1.7f, 0), g + glm::vec3(0, 2.5f, -30), 60.0f, 1.6f);
  render::FrameStats stats;
  render::ComputeRaster::WorkCounts work;
  Image8 bare = render(cam, false), with = render(cam, true, &stats, GetParam() ? &work : nullptr);
  EXPECT_EQ(stats.instancesDrawn, 8u);  // in the view, so drawn: only the rasteriser finds them hidden
  EXPECT_EQ(countIn(diffMask(bare, with), 0, 0, int(kSize.width), int(kSize.height)), 0u);
  if (GetParam()) {
    std::printf("clusters skipped %u, triangles set up %u, drawn %u\n", work.clustersSkipped,
                work.trianglesSetUp, work.triangles);
    EXPECT_GE(work.clustersSkipped, 8u);  // at least a cluster a tree
    EXPECT_GT(work.trianglesSetUp, 0u);   // the wall's
  }
}

INSTANTIATE_TEST_SUITE_P(Raster, ModelRender, ::testing::Bool(), [](const ::testing::TestParamInfo<bool>& p) {
  return p.param ? "Compute" : "Pipeline";
});

}  // namespace
}  // namespace oe
