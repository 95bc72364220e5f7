// The compute rasteriser against the graphics pipeline on the default scene's terrain (lavapipe,
// validation on): the same picture from far, from the ground (triangles cut by the near plane and
// large ones drawn as tiles) and with the brush ring; differences only along edges.
#include <gtest/gtest.h>

#include "ImageChecks.h"
#include "core/mesh/MarchingCubes.h"
#include "core/voxel/generators/Generator.h"
#include "render/OffscreenTarget.h"
#include "render/Renderer.h"
#include "render/VulkanContext.h"

namespace oe {
namespace {

constexpr VkExtent2D kSize{320, 180};

class ComputeRaster : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Box b = presetBounds("default", {256, 128, 256});
    world_ = new World(b);
    std::string err;
    generateWorld(*world_, *makeGenerator("default", 1, b, &err));
    mesh_ = new TerrainMesh(*world_);
    changed_ = new std::vector<ChunkCoord>(mesh_->update(*world_, MarchingCubes()));
  }
  static void TearDownTestSuite() {
    delete changed_;
    delete mesh_;
    delete world_;
  }
  void SetUp() override {
    vk::ContextOptions o;
    o.validation = true;
    auto c = vk::VulkanContext::create(o);
    ASSERT_TRUE(c) << c.error();
    ctx_ = std::move(c.value());
    ASSERT_TRUE(ctx_->bufferDeviceAddress());
  }
  void TearDown() override {
    size_t n = ctx_ ? ctx_->validationMessageCount() : 0;
    auto msgs = ctx_ ? ctx_->validationMessages() : std::vector<std::string>{};
    ctx_.reset();
    EXPECT_EQ(n, 0u) << (msgs.empty() ? "" : msgs[0]);
  }
  Image8 render(const render::FrameParams& p, bool compute, uint32_t scale = 2) {
    render::RendererOptions o = render::RendererOptions::forDevice(*ctx_);
    o.computeRaster = compute;
    o.computeScale = scale;
    o.msaa = VK_SAMPLE_COUNT_1_BIT;
    render::Renderer r(*ctx_, o);
    r.updateChunks(*world_, *mesh_, *changed_);
    render::OffscreenTarget target(*ctx_, kSize);
    EXPECT_TRUE(r.render(p, target));
    stats_ = r.lastFrame();
    return target.readPixels();
  }
  // Renders through both paths and checks that they agree.
  void expectSamePicture(const render::FrameParams& p, uint32_t scale, double maxDiffering) {
    Image8 pipeline = render(p, false);
    render::FrameStats pipelineStats = stats_;
    Image8 compute = render(p, true, scale);
    EXPECT_EQ(stats_.chunksDrawn, pipelineStats.chunksDrawn);
    EXPECT_EQ(stats_.trianglesDrawn, pipelineStats.trianglesDrawn);
    EXPECT_GT(stats_.trianglesDrawn, 1000u);
    // Edges (antialiased by supersampling in one, not in the other) may differ; surfaces may not.
    double differing = test::fractionDiffering(pipeline, compute, 40);
    EXPECT_LT(differing, maxDiffering);
    // Not a picture of nothing: both show terrain and sky.
    size_t sky = 0, ground = 0;
    for (int y = 0; y < int(kSize.height); ++y)
      for (int x = 0; x < int(kSize.width); ++x) (test::isSky(test::pixel(compute, x, y)) ? sky : ground)++;
    EXPECT_GT(ground, size_t(kSize.width * kSize.height) / 5);
  }
  static float surfaceY(int x, int z) {
    for (int y = world_->bounds().max.y - 1; y > 0; --y)
      if (world_->get({x, y, z}).solid()) return float(y);
    return 0.0f;
  }
  static Camera overview() {
    glm::vec3 lo(world_->bounds().min), hi(world_->bounds().max), size = hi - lo, c = 0.5f * (lo + hi);
    return Camera::lookAt({c.x - 0.42f * size.x, lo.y + 0.95f * size.y, c.z + 0.62f * size.z},
                          {c.x + 0.05f * size.x, lo.y + 0.22f * size.y, c.z - 0.05f * size.z}, 60.0f,
                          float(kSize.width) / float(kSize.height));
  }

  static World* world_;
  static TerrainMesh* mesh_;
  static std::vector<ChunkCoord>* changed_;
  std::unique_ptr<vk::VulkanContext> ctx_;
  render::FrameStats stats_;
};
World* ComputeRaster::world_ = nullptr;
TerrainMesh* ComputeRaster::mesh_ = nullptr;
std::vector<ChunkCoord>* ComputeRaster::changed_ = nullptr;

TEST_F(ComputeRaster, OverviewMatchesThePipeline) {
  render::FrameParams p;
  p.camera = overview();
  expectSamePicture(p, 2, 0.01);  // measured 0.25% on lavapipe
}

TEST_F(ComputeRaster, OneSampleAPixelMatchesToo) {
  render::FrameParams p;
  p.camera = overview();
  expectSamePicture(p, 1, 0.005);  // measured 0.002%
}

TEST_F(ComputeRaster, GroundViewWithNearClippedTrianglesMatches) {
  // Half a metre above the meadow, looking along it: the nearest triangles cross the near plane
  // and cover much of the image, so they go through clipping and the tile pass.
  glm::vec3 eye(-51.0f, surfaceY(-51, 51) + 1.5f, 51.0f);
  render::FrameParams p;
  p.camera = Camera::lookAt(eye, eye + glm::vec3(30.0f, -3.0f, -20.0f), 70.0f,
                            float(kSize.width) / float(kSize.height));
  p.camera.nearPlane = 0.3f;
  expectSamePicture(p, 2, 0.01);  // measured 0.17%
}

TEST_F(ComputeRaster, BrushRingIsDrawn) {
  glm::vec3 centre(-51.0f, surfaceY(-51, 51), 51.0f);
  render::FrameParams p;
  p.camera =
      Camera::lookAt(centre + glm::vec3(0, 45, 60), centre, 60.0f, float(kSize.width) / float(kSize.height));
  Image8 bare = render(p, true);
  p.brush = glm::vec4(centre, 8.0f);
  Image8 ring = render(p, true);
  size_t red = 0;
  for (int y = 0; y < int(kSize.height); ++y)
    for (int x = 0; x < int(kSize.width); ++x) red += test::isRed(test::pixel(ring, x, y)) ? 1 : 0;
  EXPECT_GT(red, 30u);
  EXPECT_GT(test::fractionDiffering(bare, ring, 40), 0.002);
}

}  // namespace
}  // namespace oe
