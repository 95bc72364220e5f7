#pragma once
// Shared set-up of the render tests: the default scene, generated and meshed once per test
// program (it takes seconds), and the validation check every rendering test ends with.
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "core/mesh/TerrainMesh.h"
#include "core/pick/Camera.h"
#include "render/vk/VulkanContext.h"

namespace oe::test {

struct DefaultScene {
  std::unique_ptr<World> world;
  std::unique_ptr<TerrainMesh> mesh;
  std::vector<ChunkCoord> chunks;  // every meshed chunk
  // Height of the topmost solid voxel in column (x, z).
  float surfaceY(int x, int z) const;
  // The view the render command uses by default.
  Camera overview(float aspect) const;
};
const DefaultScene& defaultScene();

// Whether the test program's contexts use 64-bit buffer atomics (--no-int64-atomics turns them
// off: the compute rasteriser's other depth path).
extern bool gInt64Atomics;
// A context with the validation layer on (a test failure when there is none); 64-bit atomics as
// gInt64Atomics says.
std::unique_ptr<vk::VulkanContext> makeValidatedContext();
std::unique_ptr<vk::VulkanContext> makeValidatedContext(bool int64Atomics);
// Destroys the context; any validation message, leaked objects included, fails the test.
void releaseExpectingNoValidationMessages(std::unique_ptr<vk::VulkanContext>& ctx);

// A test of both raster paths on the default scene: a validated context that can run the compute
// rasteriser, released at the end with no validation message.
class RasterPathsTest : public ::testing::Test {
 protected:
  static const DefaultScene& scene() { return defaultScene(); }
  void SetUp() override {
    ctx_ = makeValidatedContext();
    ASSERT_TRUE(ctx_);
    ASSERT_TRUE(ctx_->computeRasterSupported());
  }
  void TearDown() override { releaseExpectingNoValidationMessages(ctx_); }
  std::unique_ptr<vk::VulkanContext> ctx_;
};

}  // namespace oe::test
