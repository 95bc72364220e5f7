// Opens a real GLFW window (under Xvfb in the test suite), presents frames of a small scene through
// the swapchain target, resizes the window and presents again, through the graphics pipeline and
// through the compute rasteriser (which copies its frame into the swapchain image). Any validation
// message fails.
#include <gtest/gtest.h>

#include <vulkan/vulkan.h>  // before GLFW, which then declares glfwCreateWindowSurface
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/mesh/MarchingCubes.h"
#include "core/voxel/generators/Generator.h"
#include "render/Renderer.h"
#include "render/vk/SwapchainTarget.h"
#include "render/vk/VulkanContext.h"

namespace oe {
namespace {

class Swapchain : public ::testing::TestWithParam<bool> {};

TEST_P(Swapchain, PresentsFramesAndSurvivesAResize) {
  ASSERT_TRUE(glfwInit()) << "no display: run under xvfb-run";
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* window = glfwCreateWindow(320, 240, "Outdoor Editor swapchain test", nullptr, nullptr);
  ASSERT_TRUE(window);
  uint32_t n = 0;
  const char** exts = glfwGetRequiredInstanceExtensions(&n);
  ASSERT_TRUE(exts) << "GLFW found no Vulkan loader";
  vk::ContextOptions o;
  o.validation = true;
  o.swapchain = true;
  o.instanceExtensions.assign(exts, exts + n);
  auto ctx = vk::VulkanContext::create(o);
  ASSERT_TRUE(ctx.ok()) << ctx.error();
  VkSurfaceKHR surface;
  ASSERT_EQ(glfwCreateWindowSurface(ctx.value()->instance(), window, nullptr, &surface), VK_SUCCESS);

  Box b = presetBounds("hills", {64, 64, 64});
  World w(b);
  std::string err;
  generateWorld(w, *makeGenerator("hills", 2, b, &err));
  TerrainMesh mesh(w);
  auto changed = mesh.update(w, MarchingCubes());
  {
    render::RendererOptions ro;
    ro.targetFormat = render::SwapchainTarget::chooseFormat(*ctx.value(), surface);
    ro.raster = GetParam() ? render::RasterPath::Compute : render::RasterPath::Pipeline;
    if (GetParam()) ro.msaa = VK_SAMPLE_COUNT_1_BIT;
    ASSERT_TRUE(!GetParam() || ctx.value()->computeRasterSupported());
    render::Renderer renderer(*ctx.value(), ro);
    renderer.updateChunks(w, mesh, changed);
    render::SwapchainTarget target(*ctx.value(), surface, {320, 240}, true);
    render::FrameParams p;
    p.camera = Camera::lookAt({0, 70, 70}, {0, 20, 0}, 60.0f, 4.0f / 3.0f);
    int presented = 0;
    for (int i = 0; i < 6; ++i, glfwPollEvents()) presented += renderer.render(p, target) ? 1 : 0;
    EXPECT_EQ(presented, 6);
    EXPECT_EQ(target.extent().width, 320u);

    glfwSetWindowSize(window, 400, 300);
    int fw = 0, fh = 0;
    for (int i = 0; i < 50 && (fw != 400 || fh != 300); ++i) {
      glfwWaitEventsTimeout(0.02);
      glfwGetFramebufferSize(window, &fw, &fh);
    }
    ASSERT_EQ(fw, 400);
    // The old swapchain may or may not report out-of-date; recreating for the new size must work.
    presented = 0;
    for (int i = 0; i < 6; ++i, glfwPollEvents()) {
      if (!renderer.render(p, target) || target.extent().width != uint32_t(fw)) {
        target.recreate({uint32_t(fw), uint32_t(fh)});
        continue;
      }
      ++presented;
    }
    EXPECT_GE(presented, 4);
    EXPECT_EQ(target.extent().width, 400u);
    EXPECT_EQ(target.extent().height, 300u);
    renderer.waitIdle();
  }
  vkDestroySurfaceKHR(ctx.value()->instance(), surface, nullptr);
  auto log = vk::destroyContext(ctx.value());  // leaked objects are reported now
  glfwDestroyWindow(window);
  glfwTerminate();
  EXPECT_EQ(log->count(), 0u) << log->first();
}

INSTANTIATE_TEST_SUITE_P(Raster, Swapchain, ::testing::Bool(), [](const ::testing::TestParamInfo<bool>& p) {
  return p.param ? "Compute" : "Pipeline";
});

}  // namespace
}  // namespace oe
