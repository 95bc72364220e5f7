// The compute rasteriser against the graphics pipeline on the default scene's terrain (lavapipe,
// validation on): the same picture from far, from the ground (triangles cut by the near plane and
// large ones drawn as tiles) and with the brush ring; differences only along edges.
#include <cstdio>

#include <gtest/gtest.h>

#include "DefaultScene.h"
#include "ImageChecks.h"
#include "render/Renderer.h"
#include "render/vk/OffscreenTarget.h"
#include "render/vk/VulkanContext.h"

namespace oe {
namespace {

constexpr VkExtent2D kSize{320, 180};

class ComputeRaster : public test::RasterPathsTest {
 protected:
  // gpuSettings: the compute rasteriser as it runs on a GPU (ComputeRaster::tune), else as this
  // device's defaults.
  Image8 render(const render::FrameParams& p, bool compute, uint32_t scale = 2, bool shadeInResolve = false,
                bool smoothEdges = true, bool gpuSettings = false) {
    render::RendererOptions o = render::RendererOptions::forDevice(*ctx_);
    o.raster = compute ? render::RasterPath::Compute : render::RasterPath::Pipeline;
    o.computeScale = scale;
    o.computeShadeInResolve = shadeInResolve;
    o.computeSmoothEdges = smoothEdges;
    o.msaa = VK_SAMPLE_COUNT_1_BIT;
    render::Renderer r(*ctx_, o);
    if (gpuSettings) r.computeRaster()->tune(0, 2048, 1, 256);
    r.updateChunks(*scene().world, *scene().mesh, scene().chunks);
    render::OffscreenTarget target(*ctx_, kSize);
    EXPECT_TRUE(r.render(p, target));
    stats_ = r.lastFrame();
    return target.readPixels();
  }
  // Renders through both paths and checks that they agree.
  void expectSamePicture(const render::FrameParams& p, uint32_t scale, double maxDiffering,
                         bool shadeInResolve = false) {
    Image8 pipeline = render(p, false);
    render::FrameStats pipelineStats = stats_;
    Image8 compute = render(p, true, scale, shadeInResolve);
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
  static float surfaceY(int x, int z) { return scene().surfaceY(x, z); }
  static Camera overview() { return scene().overview(float(kSize.width) / float(kSize.height)); }
  // Just above the meadow, looking along it: the nearest triangles cross the near plane and cover
  // much of the image, so they go through clipping and the tile pass.
  static Camera nearTheGround() {
    glm::vec3 eye(-51.0f, surfaceY(-51, 51) + 1.5f, 51.0f);
    Camera c = Camera::lookAt(eye, eye + glm::vec3(30.0f, -3.0f, -20.0f), 70.0f,
                              float(kSize.width) / float(kSize.height));
    c.nearPlane = 0.3f;
    return c;
  }

  render::FrameStats stats_;
};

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

TEST_F(ComputeRaster, ShadingInTheResolveMatchesToo) {
  // Each distinct fragment of a pixel's 2x2 samples shaded once, at its first sample.
  render::FrameParams p;
  p.camera = overview();
  expectSamePicture(p, 2, 0.01, true);
}

TEST_F(ComputeRaster, EdgeSmoothingAtOneSampleComesCloserToSupersampling) {
  // From the ground: the horizon and the ridges make long, shallow edges.
  glm::vec3 eye(-51.0f, surfaceY(-51, 51) + 4.0f, 51.0f);
  render::FrameParams p;
  p.camera = Camera::lookAt(eye, eye + glm::vec3(30.0f, 2.0f, -20.0f), 60.0f,
                            float(kSize.width) / float(kSize.height));
  Image8 sharp = render(p, true, 1, false, false);
  Image8 smoothed = render(p, true, 1, false, true);
  Image8 supersampled = render(p, true, 2);
  // Few pixels change, and where the sharp picture stands out from the supersampled one (its
  // staircases), the smoothed one comes nearer to it.
  double changed = test::fractionDiffering(sharp, smoothed, 8);
  EXPECT_GT(changed, 0.002);
  EXPECT_LT(changed, 0.1);
  auto d = [](test::Rgb8 u, test::Rgb8 v) {
    return std::abs(u.r - v.r) + std::abs(u.g - v.g) + std::abs(u.b - v.b);
  };
  double sharpError = 0, smoothedError = 0;
  size_t edges = 0;
  for (int y = 0; y < int(kSize.height); ++y)
    for (int x = 0; x < int(kSize.width); ++x) {
      test::Rgb8 a = test::pixel(sharp, x, y), b = test::pixel(smoothed, x, y),
                 r = test::pixel(supersampled, x, y);
      if (d(a, r) < 48) continue;
      ++edges, sharpError += d(a, r), smoothedError += d(b, r);
    }
  std::printf("%zu edge pixels: error sharp %.1f, smoothed %.1f\n", edges, sharpError / double(edges),
              smoothedError / double(edges));
  EXPECT_GT(edges, 100u);
  EXPECT_LT(smoothedError, 0.8 * sharpError);
}

TEST_F(ComputeRaster, GroundViewWithNearClippedTrianglesMatches) {
  render::FrameParams p;
  p.camera = nearTheGround();
  expectSamePicture(p, 2, 0.01);  // measured 0.17%
}

TEST_F(ComputeRaster, GpuSettingsDrawTheSamePicture) {
  // A thread a small triangle and tile rows stepped together by a subgroup (as on a GPU) against
  // 64 threads a workgroup and each column's own rows (as on a CPU device): the same fragments
  // win, so the same picture (the near triangles of this view go through the tile pass).
  render::FrameParams p;
  p.camera = nearTheGround();
  Image8 gpu = render(p, true, 1, false, false, true);
  Image8 cpu = render(p, true, 1, false, false, false);
  EXPECT_EQ(test::fractionDiffering(gpu, cpu, 8), 0.0);
}

TEST_F(ComputeRaster, BothDepthPathsDrawTheSamePicture) {
  // Depth and id in one 64-bit atomicMin, or a depth pass and then an id pass: of the fragments at
  // a pixel's nearest depth (two triangles meeting on a pixel centre), both keep the least id.
  // Each path on a context of its own, whatever this run's contexts use (the ctest entry without
  // 64-bit atomics turns them off for the whole program).
  render::FrameParams p;
  p.camera = nearTheGround();
  std::unique_ptr<vk::VulkanContext> own = std::move(ctx_);
  auto renderOn = [&](bool atomics) {
    ctx_ = test::makeValidatedContext(atomics);
    EXPECT_TRUE(ctx_);
    if (!ctx_) return Image8{};
    EXPECT_EQ(ctx_->bufferInt64Atomics(), atomics) << "the device must offer 64-bit buffer atomics";
    Image8 im = render(p, true, 1, false, false, true);
    test::releaseExpectingNoValidationMessages(ctx_);
    return im;
  };
  Image8 oneWord = renderOn(true), twoPasses = renderOn(false);
  ctx_ = std::move(own);
  ASSERT_FALSE(oneWord.pixels.empty());
  EXPECT_EQ(test::fractionDiffering(oneWord, twoPasses, 0), 0.0);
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
  EXPECT_GT(test::fractionDiffering(bare, ring, 40), 0.0015);  // 87 of 320 x 180 pixels (114 here)
}

}  // namespace
}  // namespace oe
