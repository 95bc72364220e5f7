// Ambient occlusion from the voxel field, seen in a picture: a tunnel cut into a dome on the flat
// preset, looked into from the sunlit meadow in front of it (sun behind the camera, shining in).
// Deep inside, only the sky's ambient light would reach; the occlusion must darken it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iterator>

#include <glm/geometric.hpp>

#include "DefaultScene.h"
#include "ImageChecks.h"
#include "core/edit/BrushStroke.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/TerrainMesh.h"
#include "core/voxel/generators/Generator.h"
#include "render/Renderer.h"
#include "render/vk/OffscreenTarget.h"

namespace oe {
namespace {

constexpr VkExtent2D kSize{320, 200};
constexpr float kGround = 24.5f;  // the flat preset's surface in a world 96 high
constexpr float kTunnelRadius = 5.0f;

// A dome of radius 30 on the plain with a tunnel of radius 5 from its west side to its middle.
std::unique_ptr<World> tunnelWorld() {
  Box b = presetBounds("flat", {128, 96, 128});
  auto w = std::make_unique<World>(b);
  std::string err;
  generateWorld(*w, *makeGenerator("flat", 1, b, &err));
  BrushStroke dome;
  dome.operation = Operation::Add;
  dome.falloff = Falloff::Constant;
  dome.centre = {0.0f, kGround, 0.0f};
  dome.radius = 30.0f;
  dome.material = 2;
  applyStroke(*w, dome);
  BrushStroke cut = dome;
  cut.operation = Operation::Subtract;
  cut.radius = kTunnelRadius;
  for (float x = -40.0f; x <= 0.0f; x += 1.0f) {
    cut.centre = {x, kGround + kTunnelRadius - 0.5f, 0.0f};
    applyStroke(*w, cut);
  }
  return w;
}

glm::ivec2 project(const Camera& cam, glm::vec3 p) {
  glm::vec4 c = cam.viewProjection() * glm::vec4(p, 1.0f);
  return {int((c.x / c.w * 0.5f + 0.5f) * float(kSize.width)),
          int((c.y / c.w * 0.5f + 0.5f) * float(kSize.height))};
}

// Mean luminance (0..255) of the 5 x 5 pixels about world point p.
double luminanceAt(const Image8& im, const Camera& cam, glm::vec3 p) {
  glm::ivec2 c = project(cam, p);
  EXPECT_TRUE(c.x >= 2 && c.y >= 2 && c.x < im.width - 2 && c.y < im.height - 2)
      << "point off screen: " << c.x << ", " << c.y;
  double sum = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      auto px =
          test::pixel(im, std::clamp(c.x + dx, 0, im.width - 1), std::clamp(c.y + dy, 0, im.height - 1));
      sum += 0.2126 * px.r + 0.7152 * px.g + 0.0722 * px.b;
    }
  return sum / 25.0;
}

// Through the graphics pipeline (false) and the compute rasteriser (true).
class TunnelOcclusion : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    ctx_ = test::makeValidatedContext();
    ASSERT_TRUE(ctx_);
    ASSERT_TRUE(!GetParam() || ctx_->computeRasterSupported());
  }
  void TearDown() override { test::releaseExpectingNoValidationMessages(ctx_); }
  std::unique_ptr<vk::VulkanContext> ctx_;
};

TEST_P(TunnelOcclusion, DeepInsideIsFarDarkerThanTheSunlitGround) {
  auto world = tunnelWorld();
  render::RendererOptions o = render::RendererOptions::forDevice(*ctx_);
  o.raster = GetParam() ? render::RasterPath::Compute : render::RasterPath::Pipeline;
  if (GetParam()) o.msaa = VK_SAMPLE_COUNT_1_BIT;
  render::FrameParams p;
  p.camera = Camera::lookAt({-62.0f, kGround + 7.0f, 0.0f}, {0.0f, kGround + 4.0f, 0.0f}, 50.0f,
                            float(kSize.width) / float(kSize.height));
  p.sunAzimuthDegrees = 270.0f;  // from the west: behind the camera, into the tunnel's mouth
  p.sunElevationDegrees = 35.0f;
  // The terrain meshed with its occlusion, and without (every vertex open) for comparison.
  auto draw = [&](bool occlusion) {
    world->markAllDirty();
    TerrainMesh mesh(*world);
    std::vector<ChunkCoord> changed = mesh.update(*world, MarchingCubes(occlusion));
    render::Renderer r(*ctx_, o);
    r.updateChunks(*world, mesh, changed);
    render::OffscreenTarget target(*ctx_, kSize);
    EXPECT_TRUE(r.render(p, target));
    Image8 im = target.readPixels();
    r.waitIdle();
    return im;
  };
  Image8 im = draw(true), open = draw(false);
  // Deep inside: the tunnel's end wall and its floor and walls over the last 10 m.
  const glm::vec3 deepPoints[] = {{4.5f, kGround + 4.5f, 0.0f},
                                  {-4.0f, kGround + 0.6f, 0.0f},
                                  {-6.0f, kGround + 4.5f, 4.2f},
                                  {-6.0f, kGround + 4.5f, -4.2f}};
  const glm::vec3 groundPoints[] = {
      {-36.0f, kGround, 7.0f}, {-36.0f, kGround, -7.0f}, {-40.0f, kGround, 0.0f}};
  auto mean = [&](const Image8& picture, const auto& points) {
    double sum = 0;
    for (glm::vec3 q : points) sum += luminanceAt(picture, p.camera, q);
    return sum / double(std::size(points));
  };
  double deep = mean(im, deepPoints), sunlit = mean(im, groundPoints), deepOpen = mean(open, deepPoints);
  RecordProperty("deep_over_sunlit", std::to_string(deep / sunlit));
  std::printf("tunnel (%s): deep %.1f (without occlusion %.1f), sunlit ground %.1f, ratio %.3f\n",
              GetParam() ? "compute" : "pipeline", deep, deepOpen, sunlit, deep / sunlit);
  if (const char* dir = std::getenv("OE_TEST_IMAGES"))
    (void)writePng(std::string(dir) + (GetParam() ? "/tunnel-compute.png" : "/tunnel-pipeline.png"), im);
  EXPECT_GT(sunlit, 60.0) << "the meadow in front of the dome is in the sun";
  EXPECT_LT(deep, 0.25 * sunlit) << "deep inside the tunnel, ambient light must be occluded";
  EXPECT_LT(deep, 0.8 * deepOpen) << "the occlusion, not the sky openness alone, darkens the depths";
  EXPECT_NEAR(sunlit, mean(open, groundPoints), 2.0) << "the open meadow is unchanged";
}

INSTANTIATE_TEST_SUITE_P(BothRasterPaths, TunnelOcclusion, ::testing::Bool(),
                         [](const auto& param) { return param.param ? "Compute" : "Pipeline"; });

}  // namespace
}  // namespace oe
