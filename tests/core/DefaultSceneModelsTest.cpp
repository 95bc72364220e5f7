// The built-in default scene's models: a forest on the plateau, trees around an open meadow with
// grass and flowers in it, and the stag at the cave mouth; every model standing on the ground.
#include <gtest/gtest.h>

#include <map>

#include "core/scene/DefaultScene.h"
#include "core/scene/GroundProbe.h"
#include "core/voxel/generators/Generator.h"
#include "core/voxel/generators/Presets.h"

namespace oe {
namespace {

class DefaultSceneModels : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Box b = presetBounds("default", kDefaultSceneSize);
    scene_ = new Scene(std::make_unique<World>(b), {"default", kDefaultSceneSeed});
    std::string err;
    generateWorld(*scene_->world, *makeGenerator("default", kDefaultSceneSeed, b, &err));
    status_ = furnishDefaultScene(*scene_, kDefaultSceneSeed);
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

TEST_F(DefaultSceneModels, AForestAMeadowAndTheStagAtTheCave) {
  ASSERT_TRUE(status_) << status_.error();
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
}

TEST_F(DefaultSceneModels, EveryModelStandsOnTheGround) {
  ASSERT_TRUE(status_) << status_.error();
  const World& w = *scene_->world;
  for (const Instance& i : scene_->instances.all()) {
    auto g = probeGround(w, i.position.x, i.position.z, i.position.y, i.position.y - 2, i.position.y + 2);
    ASSERT_TRUE(g) << scene_->catalog[i.type].name << " at " << i.position.x << ", " << i.position.z;
    EXPECT_NEAR(g->point.y, i.position.y, 0.5f) << scene_->catalog[i.type].name;
  }
}

}  // namespace
}  // namespace oe
