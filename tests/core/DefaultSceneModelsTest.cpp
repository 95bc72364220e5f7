// The built-in default scene: a 4 km streamed world whose middle is furnished (a forest on the
// plateau, trees around an open meadow with grass and flowers in it, the stag at the cave mouth),
// every model standing on the ground, and the view starting on the middle.
#include <gtest/gtest.h>

#include <glm/common.hpp>

#include <set>
#include <string>
#include <tuple>

#include "core/scene/DefaultScene.h"
#include "core/scene/GroundProbe.h"
#include "core/scene/StartCamera.h"
#include "core/voxel/generators/Generator.h"
#include "core/voxel/generators/Presets.h"

namespace oe {
namespace {

class DefaultSceneModels : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto s = makeDefaultScene();
    if (!s) {
      status_ = Error{s.error()};
      return;
    }
    scene_ = new Scene(std::move(s.value()));
  }
  static void TearDownTestSuite() { delete scene_; }
  // Instances of a type within radius of p on x/z.
  static int near(const char* type, glm::vec3 p, float radius) {
    int n = 0;
    uint32_t t = *scene_->catalog.indexOf(type);
    for (const Instance& i : scene_->instances.all())
      n += i.type == t && glm::length(glm::vec2(i.position.x - p.x, i.position.z - p.z)) < radius;
    return n;
  }
  static Scene* scene_;
  static Status status_;
};
Scene* DefaultSceneModels::scene_ = nullptr;
Status DefaultSceneModels::status_;

TEST_F(DefaultSceneModels, AFourKilometreWorldThatHoldsNoVoxels) {
  ASSERT_TRUE(scene_) << status_.error();
  const World& w = *scene_->world;
  EXPECT_GE(w.bounds().size().x, 4096);
  EXPECT_GE(w.bounds().size().z, 4096);
  EXPECT_TRUE(*validateWholeWorld(w.bounds())) << "too large to hold whole: streamed";
  EXPECT_EQ(w.editedChunkCount(), 0u);
  EXPECT_EQ(w.generatedBy(), (World::Origin{"default", kDefaultSceneSeed, kGeneratorVersion}));
  EXPECT_EQ(w.contentHash(), World(w.bounds()).contentHash())
      << "the middle's chunks, made to furnish it, are dropped again";
}

TEST_F(DefaultSceneModels, AForestAMeadowAndTheStagAtTheCave) {
  ASSERT_TRUE(scene_) << status_.error();
  DefaultLandmarks at = defaultLandmarks(kDefaultSceneSeed, scene_->world->bounds());
  EXPECT_GE(near("conifer", at.plateau, 45) + near("broadleaf", at.plateau, 45), 40) << "a forest";
  EXPECT_GE(near("grass", at.meadow, at.meadowRadius), 300) << "grass in the meadow";
  EXPECT_GE(near("flowers", at.meadow, at.meadowRadius), 30);
  // The meadow stays open: no tree on it, trees around it.
  EXPECT_EQ(
      near("broadleaf", at.meadow, 0.8f * at.meadowRadius) + near("birch", at.meadow, 0.8f * at.meadowRadius),
      0);
  EXPECT_GE(
      near("broadleaf", at.meadow, at.meadowRadius + 22) + near("birch", at.meadow, at.meadowRadius + 22),
      10);
  EXPECT_GE(near("rock_boulder", at.valley, 40) + near("bush", at.valley, 40), 5) << "the valley";
  EXPECT_EQ(near("stag", at.caveMouth, 10), 1) << "the stag at the cave mouth";
  // Everything stands in the middle, where the start camera looks.
  for (const Instance& i : scene_->instances.all())
    EXPECT_LT(glm::length(glm::vec2(i.position.x - at.plateau.x, i.position.z - at.plateau.z)),
              2.0f * at.width);
}

TEST_F(DefaultSceneModels, EveryModelStandsOnTheGround) {
  ASSERT_TRUE(scene_) << status_.error();
  // The ground under the models, as a streamed session makes it: the generator's chunks there (in
  // a world of its own: the scene's stays as made).
  World w(scene_->world->bounds());
  std::string err;
  auto gen = makeGenerator("default", kDefaultSceneSeed, w.bounds(), &err);
  ASSERT_TRUE(gen) << err;
  std::set<std::tuple<int, int, int>> made;
  for (const Instance& i : scene_->instances.all())
    for (int y = w.chunkBox().min.y; y < w.chunkBox().max.y; ++y) {
      ChunkCoord c = chunkOf(IVec3(int(std::floor(i.position.x)), 0, int(std::floor(i.position.z))));
      c.y = y;
      if (made.insert({c.x, c.y, c.z}).second) generateWorldChunk(w.bounds(), *gen, c, *w.chunk(c));
    }
  for (const Instance& i : scene_->instances.all()) {
    auto g = probeGround(w, i.position.x, i.position.z, i.position.y, i.position.y - 2, i.position.y + 2);
    ASSERT_TRUE(g) << scene_->catalog[i.type].name << " at " << i.position.x << ", " << i.position.z;
    EXPECT_NEAR(g->point.y, i.position.y, 0.5f) << scene_->catalog[i.type].name;
  }
}

TEST_F(DefaultSceneModels, TheViewStartsOnTheMiddleAndTheBookmarksReachTheCaveAndTheCountry) {
  ASSERT_TRUE(scene_) << status_.error();
  DefaultLandmarks at = defaultLandmarks(kDefaultSceneSeed, scene_->world->bounds());
  Camera c = startCamera(*scene_, 60.0f, 16.0f / 9.0f);
  // Looking down at the middle from its south-west, as the 256 m scene's overview did.
  glm::vec3 toMeadow = glm::normalize(at.meadow - c.position);
  EXPECT_GT(glm::dot(c.forward(), toMeadow), 0.8f);
  EXPECT_LT(glm::length(c.position - at.meadow), 300.0f);
  std::set<std::string> names;
  for (const CameraBookmark& b : scene_->settings.cameras) names.insert(b.name);
  EXPECT_EQ(names, (std::set<std::string>{"start", "F5", "F6", "F7"}));
  // Every bookmark's eye is in the open air, above the ground of its column.
  const Box& bounds = scene_->world->bounds();
  std::string err;
  auto gen = makeGenerator("default", kDefaultSceneSeed, bounds, &err);
  ASSERT_TRUE(gen) << err;
  for (const CameraBookmark& b : scene_->settings.cameras) {
    IVec3 p(glm::floor(b.position));
    ASSERT_TRUE(bounds.contains(p)) << b.name;
    Chunk ch;
    int top = bounds.min.y;
    for (int cy = bounds.max.y / kChunkEdge - 1; cy >= 0 && top == bounds.min.y; --cy) {
      gen->generateChunk(chunkOf({p.x, cy * kChunkEdge, p.z}), ch);
      IVec3 l = localOf(p);
      for (int y = kChunkEdge - 1; y >= 0 && top == bounds.min.y; --y)
        if (ch.get(l.x, y, l.z).solid()) top = cy * kChunkEdge + y + 1;
    }
    EXPECT_GT(b.position.y, float(top) + 5.0f) << b.name;
  }
}

}  // namespace
}  // namespace oe
