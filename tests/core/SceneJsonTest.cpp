#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/io/SceneJson.h"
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
    world_ = std::make_unique<World>(b);
    std::string err;
    generateWorld(*world_, *makeGenerator("default", 3, b, &err));
    text_ = sceneToJson(*world_, {"default", 3});
  }
  std::unique_ptr<World> world_;
  std::string text_;
};

TEST_F(SceneJson, RoundTripIsBitExact) {
  auto r = sceneFromJson(text_);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->world->contentHash(), world_->contentHash());
  EXPECT_EQ(r->meta.generator, "default");
  EXPECT_EQ(r->meta.seed, 3u);
  auto doc = nlohmann::json::parse(text_);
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
  { auto d = doc; d["version"] = 2; expectError(d, "newer"); }
  { auto d = doc; d["version"] = "one"; expectError(d, "version"); }
  { auto d = doc; d["format"] = "other"; expectError(d, "format"); }
  { auto d = doc; d["bounds"]["min"] = {0, 0}; expectError(d, "bounds"); }
  { auto d = doc; d["bounds"]["max"][0] = 33; expectError(d, "multiples"); }
  { auto d = doc; d["seed"] = -4; expectError(d, "seed"); }
  { auto d = doc; d["chunks"] = "all"; expectError(d, "chunks"); }
  { auto d = doc; d["chunks"][0]["c"] = {99, 0, 0}; expectError(d, "outside"); }
  { auto d = doc; d["chunks"].push_back(d["chunks"][0]); expectError(d, "twice"); }
  { auto d = doc; d["chunks"][0].erase("zstd"); d["chunks"][0].erase("uniform"); expectError(d, "neither"); }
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
  { auto d = doc; for (auto& c : d["chunks"]) if (c.contains("zstd")) { c["zstd"] = "@@@@"; break; } expectError(d, "base64"); }
  { auto d = doc; d["chunks"][0] = {{"c", d["chunks"][0]["c"]}, {"uniform", {300, 0}}}; expectError(d, "uniform"); }
  EXPECT_FALSE(sceneFromJson("{not json").ok());
  EXPECT_FALSE(sceneFromJson("").ok());
}

}  // namespace
}  // namespace oe
