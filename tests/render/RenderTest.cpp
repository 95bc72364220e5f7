// Renders real frames with Vulkan (lavapipe on machines without a GPU), validation layer on: any
// validation message fails the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <glm/geometric.hpp>

#include "DefaultScene.h"
#include "ImageChecks.h"
#include "core/mesh/MarchingCubes.h"
#include "core/voxel/generators/Generator.h"
#include "render/Renderer.h"
#include "render/vk/GpuResources.h"
#include "render/vk/OffscreenTarget.h"
#include "render/vk/VulkanContext.h"

namespace oe {
namespace {

using test::pixel;

constexpr VkExtent2D kSize{320, 180};

std::unique_ptr<vk::VulkanContext> makeContext() {
  return test::makeValidatedContext();
}

class RenderDefaultScene : public ::testing::Test {
 protected:
  static const test::DefaultScene& scene() { return test::defaultScene(); }
  void SetUp() override {
    ctx_ = makeContext();
    ASSERT_TRUE(ctx_);
    renderer_ = std::make_unique<render::Renderer>(*ctx_, render::RendererOptions::forDevice(*ctx_));
    renderer_->updateChunks(*scene().world, *scene().mesh, scene().chunks);
  }
  void TearDown() override {
    renderer_.reset();
    ASSERT_TRUE(ctx_);
    test::releaseExpectingNoValidationMessages(ctx_);
  }

  static Camera overview() { return scene().overview(16.0f / 9.0f); }
  Image8 render(const render::FrameParams& p) {
    render::OffscreenTarget target(*ctx_, kSize);
    EXPECT_TRUE(renderer_->render(p, target));
    return target.readPixels();
  }
  static float surfaceY(int x, int z) { return scene().surfaceY(x, z); }

  std::unique_ptr<vk::VulkanContext> ctx_;
  std::unique_ptr<render::Renderer> renderer_;
};

TEST_F(RenderDefaultScene, SkyAboveTerrainBelowWithGrassAndRock) {
  render::FrameParams p;
  p.camera = overview();
  Image8 im = render(p);
  ASSERT_EQ(im.width, 320);
  int skyTop = 0, skyBottom = 0, green = 0, grey = 0, terrain = 0;
  for (int x = 0; x < im.width; ++x) {
    skyTop += test::isSky(pixel(im, x, 2));
    skyBottom += test::isSky(pixel(im, x, im.height - 3));
  }
  for (int y = im.height / 3; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      auto c = pixel(im, x, y);
      if (test::isSky(c)) continue;
      ++terrain;
      green += test::isGreen(c);
      grey += test::isGrey(c);
    }
  EXPECT_GT(skyTop, im.width * 9 / 10) << "the top row should be sky";
  EXPECT_LT(skyBottom, im.width / 10) << "the bottom row should be terrain";
  double g = double(green) / terrain, r = double(grey) / terrain;
  EXPECT_GT(g, 0.25) << "grass fraction";
  EXPECT_LT(g, 0.85);
  EXPECT_GT(r, 0.05) << "rock fraction";
  EXPECT_LT(r, 0.60);
}

TEST_F(RenderDefaultScene, BrushRingAppearsOnlyWhereRequested) {
  // The meadow of the default scene.
  int mx = -51, mz = 51;
  glm::vec3 centre(float(mx), surfaceY(mx, mz), float(mz));
  render::FrameParams p;
  p.camera = Camera::lookAt(centre + glm::vec3(0, 45, 60), centre, 60.0f, 16.0f / 9.0f);
  Image8 without = render(p);
  p.brush = glm::vec4(centre, 8.0f);
  Image8 with = render(p);
  auto redPixels = [](const Image8& im, int* sx, int* sy) {
    int n = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x)
        if (test::isRed(pixel(im, x, y))) ++n, *sx += x, *sy += y;
    return n;
  };
  int ax = 0, ay = 0, bx = 0, by = 0;
  EXPECT_EQ(redPixels(without, &ax, &ay), 0);
  int n = redPixels(with, &bx, &by);
  ASSERT_GT(n, 30);  // a ring of about 15 px radius, 1-2 px wide
  // The ring is centred where the brush centre projects (the image centre: the camera looks at it).
  EXPECT_NEAR(double(bx) / n, kSize.width / 2.0, 20.0);
  EXPECT_NEAR(double(by) / n, kSize.height / 2.0, 20.0);
}

TEST_F(RenderDefaultScene, SunDirectionChangesTheShadows) {
  render::FrameParams p;
  p.camera = overview();
  p.sunAzimuthDegrees = 135;
  p.sunElevationDegrees = 40;
  Image8 a = render(p);
  p.sunAzimuthDegrees = 290;
  p.sunElevationDegrees = 20;
  Image8 b = render(p);
  EXPECT_GT(test::fractionDiffering(a, b, 30), 0.10);
  // Without shadows the cliff's shadow disappears: the image brightens where it was.
  p.sunAzimuthDegrees = 135;
  p.sunElevationDegrees = 40;
  p.shadows = false;
  Image8 c = render(p);
  double diff = test::fractionDiffering(a, c, 30);
  EXPECT_GT(diff, 0.01);
  long sumA = 0, sumC = 0;
  for (size_t i = 0; i < a.pixels.size(); i += 4) sumA += a.pixels[i + 1], sumC += c.pixels[i + 1];
  EXPECT_GT(sumC, sumA);
}

TEST_F(RenderDefaultScene, ThePlateauShadowsTheValleyBesideItsCliff) {
  // Find the cliff along z = 0: the largest rise of the surface between neighbouring columns.
  int cliffX = 0;
  float rise = 0;
  for (int x = -100; x < 100; ++x) {
    float d = surfaceY(x + 1, 0) - surfaceY(x, 0);
    if (d > rise) rise = d, cliffX = x;
  }
  ASSERT_GT(rise, 8.0f);
  glm::vec3 valley(float(cliffX - 6), surfaceY(cliffX - 6, 0), 0.0f);  // at the foot, west of it
  glm::vec3 top(float(cliffX + 14), surfaceY(cliffX + 14, 0), 0.0f);   // on the plateau
  render::FrameParams p;
  glm::vec3 mid = 0.5f * (valley + top);
  p.camera = Camera::lookAt(mid + glm::vec3(-30, 70, 1), mid, 60.0f, 16.0f / 9.0f);
  p.sunAzimuthDegrees = 90;  // from the east, low: the cliff's shadow falls west onto the valley
  p.sunElevationDegrees = 25;
  Image8 lit = render(p);
  p.shadows = false;
  Image8 unshadowed = render(p);
  auto lum = [&](const Image8& im, glm::vec3 w) {
    glm::vec4 c = p.camera.viewProjection() * glm::vec4(w, 1.0f);
    Camera cam = p.camera;
    cam.aspect = float(kSize.width) / float(kSize.height);
    c = cam.viewProjection() * glm::vec4(w, 1.0f);
    int x = int((c.x / c.w * 0.5f + 0.5f) * float(im.width)),
        y = int((c.y / c.w * 0.5f + 0.5f) * float(im.height));
    EXPECT_TRUE(x >= 2 && y >= 2 && x < im.width - 2 && y < im.height - 2) << "point off screen";
    double sum = 0;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        auto px = pixel(im, std::clamp(x + dx, 0, im.width - 1), std::clamp(y + dy, 0, im.height - 1));
        sum += 0.2126 * px.r + 0.7152 * px.g + 0.0722 * px.b;
      }
    return sum / 25.0;
  };
  EXPECT_LT(lum(lit, valley), 0.75 * lum(unshadowed, valley))
      << "the valley at the cliff's foot should be in shadow";
  EXPECT_NEAR(lum(lit, top), lum(unshadowed, top), 0.1 * lum(unshadowed, top))
      << "the plateau top is in the sun";
}

TEST_F(RenderDefaultScene, MatchesTheGoldenImage) {
  // To update after an intended visual change:
  //   OE_UPDATE_GOLDEN=1 build/tests/render/oe_render_tests --gtest_filter='*Golden*'
  render::FrameParams p;
  p.camera = overview();
  Image8 im = render(p);
  std::string path = std::string(OE_GOLDEN_DIR) + "/default_overview_320x180.png";
  if (std::getenv("OE_UPDATE_GOLDEN")) {
    ASSERT_TRUE(writePng(path, im).ok());
    GTEST_SKIP() << "golden image updated: " << path;
  }
  auto golden = readPng(path);
  ASSERT_TRUE(golden.ok()) << golden.error();
  ASSERT_EQ(golden->width, im.width);
  ASSERT_EQ(golden->height, im.height);
  if (golden->channels != im.channels) GTEST_FAIL() << "golden has " << golden->channels << " channels";
  // A few pixels may differ where a triangle edge or a shadow-map texel falls on the other side
  // of a sample; on the whole the picture must be the same.
  double f = test::fractionDiffering(golden.value(), im, 24),
         mean = test::meanAbsDifference(golden.value(), im);
  if (f >= 0.005 || mean >= 1.0) (void)writePng(path + ".actual.png", im);
  EXPECT_LT(f, 0.005)
      << "fraction of pixels differing by more than 24/255; actual image written beside the golden";
  EXPECT_LT(mean, 1.0) << "mean difference per channel (of 255); actual image written beside the golden";
}

TEST_F(RenderDefaultScene, FrustumCullingSkipsChunksBehindTheCamera) {
  render::FrameParams p;
  Box b = scene().world->bounds();
  glm::vec3 eye(float(b.min.x) + 10.0f, 90.0f, 0.0f);
  p.camera =
      Camera::lookAt(eye, eye + glm::vec3(-1, -0.3f, 0), 60.0f, 16.0f / 9.0f);  // facing out of the world
  (void)render(p);
  EXPECT_GT(renderer_->lastFrame().chunksCulled, renderer_->terrain().chunks().size() / 2);
  p.camera = overview();
  (void)render(p);
  EXPECT_GT(renderer_->lastFrame().chunksDrawn, renderer_->lastFrame().chunksCulled);
}

TEST_F(RenderDefaultScene, GpuQualityOptionsRenderTheSameScene) {
  // The options GPUs get (4x MSAA, texture detail at every distance, four shadow taps) also run
  // here, validation-clean, and give the same picture up to detail.
  render::FrameParams p;
  p.camera = overview();
  Image8 cpu = render(p);
  render::RendererOptions o;  // GPU defaults
  renderer_ = std::make_unique<render::Renderer>(*ctx_, o);
  renderer_->updateChunks(*scene().world, *scene().mesh, scene().chunks);
  Image8 gpu = render(p);
  EXPECT_LT(test::fractionDiffering(cpu, gpu, 60), 0.10);
  EXPECT_GT(test::fractionDiffering(cpu, gpu, 2), 0.01);  // but not identical: detail and AA differ
}

// The sky follows the sun: at the horizon towards a low sun it glows warm (more red than blue), less
// so away from it; under a high sun the horizon is blue-white all round.
TEST(RenderSky, ALowSunWarmsTheHorizonTowardsItAndAHighSunLeavesItBlue) {
  auto ctx = makeContext();
  ASSERT_TRUE(ctx);
  {
    render::Renderer r(*ctx, render::RendererOptions::forDevice(*ctx));
    // Mean red minus blue (0..255) of the rows just above the horizon, looking level at azimuth az.
    auto warmth = [&](float sunElevation, float az) {
      render::FrameParams p;
      p.sunAzimuthDegrees = 135.0f;
      p.sunElevationDegrees = sunElevation;
      glm::vec3 eye(0.0f, 50.0f, 0.0f);
      float a = glm::radians(az);
      p.camera = Camera::lookAt(eye, eye + glm::vec3(std::sin(a), 0.0f, -std::cos(a)), 60.0f, 16.0f / 9.0f);
      render::OffscreenTarget target(*ctx, kSize);
      EXPECT_TRUE(r.render(p, target));
      Image8 im = target.readPixels();
      double sum = 0;
      int n = 0;
      for (int y = int(kSize.height) / 2 - 8; y < int(kSize.height) / 2 - 1; ++y)
        for (int x = 0; x < im.width; ++x, ++n) sum += double(pixel(im, x, y).r) - double(pixel(im, x, y).b);
      return sum / n;
    };
    double lowToward = warmth(4.0f, 135.0f), lowAway = warmth(4.0f, 315.0f);
    double highToward = warmth(60.0f, 135.0f), highAway = warmth(60.0f, 315.0f);
    SCOPED_TRACE(::testing::Message() << "red - blue: low sun " << lowToward << " towards, " << lowAway
                                      << " away; high sun " << highToward << ", " << highAway);
    EXPECT_GT(lowToward, 30.0);
    EXPECT_GT(lowToward, lowAway + 20.0);
    EXPECT_LT(highToward, 0.0);
    EXPECT_LT(highAway, 0.0);
    r.waitIdle();
  }
  test::releaseExpectingNoValidationMessages(ctx);
}

TEST(RenderLifetime, RepeatedCreateUploadDestroyLeaksNothing) {
  Box b = presetBounds("hills", {96, 64, 96});
  World w(b);
  std::string err;
  generateWorld(w, *makeGenerator("hills", 3, b, &err));
  TerrainMesh mesh(w);
  auto all = mesh.update(w, MarchingCubes());
  auto ctx = makeContext();
  ASSERT_TRUE(ctx);
  for (int round = 0; round < 3; ++round) {
    render::Renderer r(*ctx, render::RendererOptions::forDevice(*ctx));
    render::OffscreenTarget target(*ctx, {64, 36});
    for (int i = 0; i < 8; ++i) {
      r.updateChunks(w, mesh, all);  // re-upload everything, replacing the old buffers
      render::FrameParams p;
      p.camera = Camera::lookAt({0, 80, 90}, {0, 20, 0}, 60.0f, 16.0f / 9.0f);
      ASSERT_TRUE(r.render(p, target));
    }
    EXPECT_EQ(r.terrain().chunks().size(),
              size_t(std::count_if(mesh.meshes().begin(), mesh.meshes().end(),
                                   [](const ChunkMesh& m) { return !m.empty(); })));
    r.clearChunks();
    EXPECT_TRUE(r.terrain().chunks().empty());
  }
  test::releaseExpectingNoValidationMessages(ctx);
}

// The check above can fail: a buffer left behind on purpose is reported when the device goes.
TEST(RenderLifetime, ALeakedBufferIsReportedWhenTheContextIsDestroyed) {
  auto ctx = makeContext();
  ASSERT_TRUE(ctx);
  vk::Buffer leaked = vk::createBuffer(*ctx, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  ASSERT_NE(leaked.buffer, VkBuffer(VK_NULL_HANDLE));
  EXPECT_EQ(ctx->validationLog()->count(), 0u) << "nothing is reported while the device lives";
  auto log = vk::destroyContext(ctx);
  EXPECT_FALSE(ctx);
  ASSERT_GT(log->count(), 0u) << "the leaked VkBuffer was not reported";
  bool named = false;
  for (const std::string& m : log->messages()) named |= m.find("VkBuffer") != std::string::npos;
  EXPECT_TRUE(named) << log->first();
}

}  // namespace
}  // namespace oe
