// `apply` and the SceneSession API are one edit path: the same operations, given as a script to
// the real executable and as calls in this process, give the same voxels and the same models.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "SceneFingerprint.h"
#include "core/io/SceneFile.h"
#include "core/scene/GroundProbe.h"
#include "core/session/SceneSession.h"

namespace oe {
namespace {

namespace fs = std::filesystem;

int runEditor(const std::string& args) {
  std::string cmd = std::string(OE_EDITOR_EXE) + " " + args + " >/dev/null 2>&1";
  return std::system(cmd.c_str());
}

BrushStroke brush(const char* name, glm::vec3 centre, float radius, float strength,
                  std::string_view op = "") {
  BrushStroke s = *brushPreset(name);
  s.centre = centre;
  s.radius = radius;
  s.strength = strength;
  if (!op.empty()) s.operation = *operationByName(op);
  return s;
}

TEST(ApplyMatchesSession, TheSameOperationsGiveTheSameVoxelsAndModels) {
  fs::path dir = fs::temp_directory_path() / ("oe-apply-session-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::string scene = (dir / "m.oescene").string();
  ASSERT_EQ(runEditor("new " + scene + " --preset flat --size 96,64,96"), 0);
  std::ofstream(dir / "ops.json") << R"({"version": 1, "operations": [
    {"brush": "sphere-smooth", "centre": [4, 16, -6], "radius": 7, "strength": 0.8},
    {"brush": "sphere-full", "operation": "subtract", "centre": [-10, 15, 8], "radius": 5, "strength": 1},
    {"scatter": "grass", "centre": [0, 16.5, 0], "radius": 18, "density": 0.4, "spacing": 0.6, "seed": 5},
    {"place": "stag", "at": [12, 17, 12], "view": [1, 0, 0], "seed": 2},
    {"brush": "smooth", "centre": [0, 16, 0], "radius": 6, "strength": 0.5},
    {"erase": "grass", "centre": [2, 16.5, 2], "radius": 5},
    {"undo": 2}, {"redo": 1}]})";
  ASSERT_EQ(runEditor("apply " + scene + " " + (dir / "ops.json").string() + " --out " +
                      (dir / "applied.oescene").string()),
            0);
  auto applied = loadScene((dir / "applied.oescene").string());
  ASSERT_TRUE(applied) << applied.error();

  auto opened = SceneSession::open(scene);
  ASSERT_TRUE(opened) << opened.error();
  SceneSession& s = *opened.value();
  ASSERT_TRUE(s.sculpt(brush("sphere-smooth", {4, 16, -6}, 7, 0.8f)));
  ASSERT_TRUE(s.sculpt(brush("sphere-full", {-10, 15, 8}, 5, 1.0f, "subtract")));
  ScatterParams sp;
  sp.type = *s.catalog().indexOf("grass");
  sp.centre = {0, 16.5f, 0}, sp.radius = 18, sp.density = 0.4f, sp.spacing = 0.6f, sp.seed = 5;
  ASSERT_TRUE(s.scatterModels(sp));
  auto ground = probeGround(s.world(), 12, 12, 17, 9, 25);
  ASSERT_TRUE(ground);
  ASSERT_TRUE(s.place({*s.catalog().indexOf("stag"), ground->point, ground->normal, {1, 0, 0}, 2}));
  ASSERT_TRUE(s.sculpt(brush("smooth", {0, 16, 0}, 6, 0.5f)));
  ASSERT_TRUE(s.erase({{2, 16.5f, 2}, 5, s.catalog().indexOf("grass")}));
  ASSERT_TRUE(s.undo() && s.undo() && s.redo());

  EXPECT_EQ(s.world().contentHash(), applied.value().world->contentHash());
  EXPECT_GT(s.instances().size(), 20u);
  EXPECT_EQ(test::sceneFingerprint(s.scene()), test::sceneFingerprint(applied.value()));
  // And the edits did something: the scene on disk before them differs.
  auto before = loadScene(scene);
  ASSERT_TRUE(before);
  EXPECT_NE(before.value().world->contentHash(), applied.value().world->contentHash());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace oe
