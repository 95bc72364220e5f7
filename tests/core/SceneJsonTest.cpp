#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/io/SceneJson.h"
#include "core/scene/Placement.h"
#include "core/util/Base64.h"
#include "core/voxel/generators/Generator.h"

namespace oe {
namespace {

TEST(Base64, RoundTripsAndRejectsBadText) {
  for (size_t n = 0; n < 20; ++n) {
    std::vector<uint8_t> d(n);
    for (size_t i = 0; i < n; ++i) d[i] = uint8_t(i * 37 + 11);
    auto back = base64Decode(base64Encode(d.data(), d.size()));
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, d);
  }
  EXPECT_EQ(base64Encode(reinterpret_cast<const uint8_t*>("Man"), 3), "TWFu");
  EXPECT_FALSE(base64Decode("TWF"));
  EXPECT_FALSE(base64Decode("TW=u"));
  EXPECT_FALSE(base64Decode("TW*u"));
  EXPECT_FALSE(base64Decode("TQ==TWFu"));
}

class SceneJson : public ::testing::Test {
 protected:
  void SetUp() override {
    Box b = presetBounds("default", {96, 64, 96});
    scene_ = Scene(std::make_unique<World>(b), {"default", 3});
    world_ = scene_.world.get();
    std::string err;
    generateWorld(*world_, *makeGenerator("default", 3, b, &err));
    text_ = sceneToJson(scene_);
  }
  Scene scene_;
  World* world_ = nullptr;  // scene_'s
  std::string text_;
};

TEST_F(SceneJson, RoundTripIsBitExact) {
  auto r = sceneFromJson(text_);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->world->contentHash(), world_->contentHash());
  EXPECT_EQ(r->settings.generator, "default");
  EXPECT_EQ(r->settings.seed, 3u);
  EXPECT_EQ(r->settings.generatorVersion, kGeneratorVersion);
  auto doc = nlohmann::json::parse(text_);
  {
    auto old = doc;  // text from builds before generator versions were written
    old.erase("generatorVersion");
    auto o = sceneFromJson(old.dump());
    ASSERT_TRUE(o.ok()) << o.error();
    EXPECT_EQ(o->settings.generatorVersion, 1);
  }
  EXPECT_EQ(doc["version"], 1);
  EXPECT_TRUE(doc["instances"].is_array());
}

TEST_F(SceneJson, WrongTypesAndDamageAreRefused) {
  auto doc = nlohmann::json::parse(text_);
  auto expectError = [&](nlohmann::json d, const char* needle) {
    auto r = sceneFromJson(d.dump());
    ASSERT_FALSE(r.ok()) << needle;
    EXPECT_NE(r.error().find(needle), std::string::npos) << r.error();
  };
  {
    auto d = doc;
    d["version"] = 2;
    expectError(d, "newer");
  }
  {
    auto d = doc;
    d["version"] = "one";
    expectError(d, "version");
  }
  {
    auto d = doc;
    d["format"] = "other";
    expectError(d, "format");
  }
  {
    auto d = doc;  // found by the fuzzer: a format that is not a string ended the program
    d["format"] = nlohmann::json::array({nlohmann::json::object({{"c", {0, 0, 0}}})});
    expectError(d, "format");
  }
  {
    auto d = doc;
    d["bounds"]["min"] = {0, 0};
    expectError(d, "bounds");
  }
  {
    auto d = doc;
    d["bounds"]["max"][0] = 33;
    expectError(d, "multiples");
  }
  {
    auto d = doc;
    d["seed"] = -4;
    expectError(d, "seed");
  }
  {
    auto d = doc;
    d["generatorVersion"] = kGeneratorVersion + 1;
    expectError(d, "generatorVersion");
  }
  {
    auto d = doc;
    d["chunks"] = "all";
    expectError(d, "chunks");
  }
  {
    auto d = doc;
    d["chunks"][0]["c"] = {99, 0, 0};
    expectError(d, "outside");
  }
  {
    auto d = doc;
    d["chunks"].push_back(d["chunks"][0]);
    expectError(d, "twice");
  }
  {
    auto d = doc;
    d["chunks"][0].erase("zstd");
    d["chunks"][0].erase("uniform");
    expectError(d, "neither");
  }
  {
    auto d = doc;
    for (auto& c : d["chunks"])
      if (c.contains("zstd")) {
        std::string s = c["zstd"];
        s[s.size() / 2] = s[s.size() / 2] == 'A' ? 'B' : 'A';  // one flipped character in the payload
        c["zstd"] = s;
        break;
      }
    expectError(d, "damaged");
  }
  {
    auto d = doc;
    for (auto& c : d["chunks"])
      if (c.contains("zstd")) {
        c["zstd"] = "@@@@";
        break;
      }
    expectError(d, "base64");
  }
  {
    auto d = doc;
    d["chunks"][0] = {{"c", d["chunks"][0]["c"]}, {"uniform", {300, 0}}};
    expectError(d, "uniform");
  }
  EXPECT_FALSE(sceneFromJson("{not json").ok());
  EXPECT_FALSE(sceneFromJson("").ok());
}

TEST(SceneJsonModels, InstancesSettingsAndUserTypesRoundTripExactly) {
  Box b = presetBounds("flat", {96, 64, 96});
  Scene scene(std::make_unique<World>(b), {"flat", 1});
  World& w = *scene.world;
  std::string err;
  generateWorld(w, *makeGenerator("flat", 1, b, &err));
  Catalog& catalog = scene.catalog;
  ASSERT_TRUE(
      catalog.addJson(R"({"types": [{"name": "big bush", "source": {"procedural": "bush"}, "scale": 2}]})"));
  InstanceSet& set = scene.instances;
  UndoStack undo;
  SceneRefs refs{w, set, catalog, undo};
  ScatterParams p;
  p.centre = {0, 16.5f, 0};
  p.radius = 20;
  p.type = *catalog.indexOf("big bush");
  p.density = 0.05f;
  p.spacing = 3;
  ASSERT_TRUE(scatter(refs, p));
  p.type = *catalog.indexOf("rock_boulder");
  ASSERT_TRUE(scatter(refs, p));
  ASSERT_GT(set.size(), 20u);
  SceneSettings& meta = scene.settings;
  meta.sunAzimuthDegrees = 200.5f;
  meta.sunElevationDegrees = 12.25f;
  meta.cameras.push_back({"meadow", {1.5f, 30, -2}, 0.7f, -0.3f, 55.0f});
  std::string text = sceneToJson(scene);
  auto back = sceneFromJson(text);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back.value().world->contentHash(), w.contentHash());
  EXPECT_EQ(back.value().settings.sunAzimuthDegrees, 200.5f);
  EXPECT_EQ(back.value().settings.cameras, meta.cameras);
  ASSERT_EQ(back.value().instances.size(), set.size());
  for (const Instance& i : set.all()) {
    const Instance* j = back.value().instances.find(i.id);
    ASSERT_TRUE(j);
    Instance k = *j;
    EXPECT_EQ(back.value().catalog[k.type].name, catalog[i.type].name);
    k.type = i.type;
    EXPECT_EQ(k, i);  // bit for bit: position, quaternion, scale, seed
  }
  EXPECT_EQ(sceneToJson(back.value()), text);
  // Damaged instance entries are refused.
  auto doc = nlohmann::json::parse(text);
  for (const char* bad : {R"({"id": 0})", R"({"type": "palm"})", R"({"rotation": [0, 0, 0, 3]})",
                          R"({"scale": -1})", R"({"position": [1e9, 0, 0]})", R"({"seed": "x"})"}) {
    auto d = doc;
    d["instances"][0].update(nlohmann::json::parse(bad));
    EXPECT_FALSE(sceneFromJson(d.dump())) << bad;
  }
}

}  // namespace
}  // namespace oe
