#include "DefaultScene.h"

#include <gtest/gtest.h>

#include "core/mesh/MarchingCubes.h"
#include "core/voxel/generators/Generator.h"

namespace oe::test {

const DefaultScene& defaultScene() {
  static const DefaultScene scene = [] {
    DefaultScene s;
    Box b = presetBounds("default", {256, 128, 256});
    s.world = std::make_unique<World>(b);
    std::string err;
    generateWorld(*s.world, *makeGenerator("default", 1, b, &err));
    s.mesh = std::make_unique<TerrainMesh>(*s.world);
    s.chunks = s.mesh->update(*s.world, MarchingCubes());
    return s;
  }();
  return scene;
}

float DefaultScene::surfaceY(int x, int z) const {
  for (int y = world->bounds().max.y - 1; y > 0; --y)
    if (world->get({x, y, z}).solid()) return float(y);
  return 0.0f;
}

Camera DefaultScene::overview(float aspect) const {
  return Camera::overview(world->bounds(), 60.0f, aspect);
}

bool gInt64Atomics = true;

std::unique_ptr<vk::VulkanContext> makeValidatedContext() {
  return makeValidatedContext(gInt64Atomics);
}

std::unique_ptr<vk::VulkanContext> makeValidatedContext(bool int64Atomics) {
  vk::ContextOptions o;
  o.validation = true;
  o.int64Atomics = int64Atomics;
  auto c = vk::VulkanContext::create(o);
  if (!c) ADD_FAILURE() << c.error();
  return c ? std::move(c.value()) : nullptr;
}

void releaseExpectingNoValidationMessages(std::unique_ptr<vk::VulkanContext>& ctx) {
  auto log = vk::destroyContext(ctx);  // leaked objects are reported now
  EXPECT_EQ(log->count(), 0u) << log->first();
}

}  // namespace oe::test
