// The real editor (window under Xvfb, lavapipe, validation on) driven by a recorded input script
// fed through its input handlers: sculpt a hill on the meadow, subtract a hole, paint rock, place
// a tree and a stag, scatter grass, undo once, save, quit. Then the saved file is checked: the
// edits and models are there, the undone scatter is not. Screenshots show the panels and the ring.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <signal.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/image/Png.h"
#include "core/io/SceneFile.h"
#include "core/pick/Camera.h"
#include "core/scene/GroundProbe.h"
#include "core/voxel/Materials.h"

namespace oe {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 960, kH = 540;

struct Exec {
  int code;
  std::string out;
};

Exec run(const std::string& args) {
  std::string cmd = std::string(OE_EDITOR_EXE) + " " + args + " 2>&1";
  Exec r{0, ""};
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class EditorE2E : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("oe-e2e-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    setenv("XDG_CONFIG_HOME", (dir_ / "config").c_str(), 1);
    ASSERT_EQ(run("new " + path("meadow.oescene") + " --preset flat --size 128,64,128").code, 0);
    camera_ = Camera::lookAt({0, 45, 50}, {0, 16, 0}, 60.0f, float(kW) / float(kH));
  }
  void TearDown() override {
    if (!getenv("OE_KEEP")) fs::remove_all(dir_);
  }
  std::string path(const char* n) const { return (dir_ / n).string(); }
  // The window pixel where a point on the meadow appears.
  std::string pixelOf(glm::vec3 p) const {
    glm::vec4 c = camera_.viewProjection() * glm::vec4(p, 1.0f);
    float x = (c.x / c.w * 0.5f + 0.5f) * kW, y = (c.y / c.w * 0.5f + 0.5f) * kH;
    return "[" + std::to_string(x) + ", " + std::to_string(y) + "]";
  }
  std::string editor(const std::string& script) {
    std::ofstream(path("input.json")) << script;
    return "edit " + path("meadow.oescene") + " --validation --raster " + raster_ + " --size " +
           std::to_string(kW) + "x" + std::to_string(kH) + " --camera 0,45,50:0,16,0 --script " +
           path("input.json");
  }
  fs::path dir_;
  Camera camera_;
  // The pictures these tests compare are of the graphics pipeline; one test times the two paths.
  std::string raster_ = "pipeline";
};

std::string click(const std::string& at, bool shift = false) {
  std::string s = shift ? ", \"shift\": true" : "";
  return "{\"cursor\": " + at + "}, {\"wait\": 1}, {\"press\": \"left\"" + s + "}, {\"release\": \"left\"" +
         s + "}, {\"wait\": 1},";
}

std::string keys(const char* k, int times) {
  std::string s;
  for (int i = 0; i < times; ++i) s += std::string("{\"key\": \"") + k + "\"},";
  return s;
}

TEST_F(EditorE2E, EditsModelsUndoAndSaveSurviveReopening) {
  const float g = 16.5f;  // the flat meadow's height
  glm::vec3 hill(-20, g, -5), hole(20, g, -5), paint(0, g, -14), tree(-8, g, 8), stag(10, g, 10),
      grass(0, g, 20);
  std::string script = std::string("{\"version\": 1, \"events\": [{\"wait\": 2},") + "{\"key\": \"1\"}," +
                       click(pixelOf(hill)) + click(pixelOf(hole), true) + "{\"key\": \"2\"}," +
                       click(pixelOf(paint)) +                       // the default paint is rock
                       "{\"key\": \"3\"}," + click(pixelOf(tree)) +  // the first model: broadleaf
                       keys("m", 10) + click(pixelOf(stag)) +        // ... the eleventh: the stag
                       keys("n", 6) + "{\"key\": \"t\"}," + click(pixelOf(grass)) +  // grass, scatter brush
                       "{\"key\": \"z\", \"ctrl\": true}, {\"wait\": 1}," +          // undo the scatter
                       "{\"key\": \"s\", \"ctrl\": true}, {\"wait\": 1}, {\"quit\": true}]}";
  // The meadow as it was, from the view the reopened scene is checked from.
  auto shotScript = [&](const char* file) {
    return std::string(
               "{\"events\": [{\"wait\": 3}, {\"cursor\": [5, 300]}, {\"wait\": 1}, {\"screenshot\": \"") +
           path(file) + "\"}]}";
  };
  Exec before = run(editor(shotScript("before.png")));
  ASSERT_EQ(before.code, 0) << before.out;
  Exec r = run(editor(script));
  ASSERT_EQ(r.code, 0) << r.out;

  auto scene = loadScene(path("meadow.oescene"));
  ASSERT_TRUE(scene) << scene.error();
  const World& w = *scene.value().world;
  auto top = [&](glm::vec3 p) { return probeGround(w, p.x, p.z, g, 0.0f, 63.0f)->point.y; };
  EXPECT_GT(top(hill), g + 1.0f) << "the hill";  // one stamp of the default brush
  EXPECT_LT(top(hole), g - 1.0f) << "the hole";
  EXPECT_NEAR(top(paint), g, 0.3f);
  EXPECT_EQ(w.get({0, 16, -14}).material, id(Material::Rock)) << "the paint";
  EXPECT_EQ(w.get({0, 16, 20}).material, id(Material::Grass));
  std::map<std::string, std::vector<glm::vec3>> byType;
  for (const Instance& i : scene.value().instances.all())
    byType[scene.value().catalog[i.type].name].push_back(i.position);
  ASSERT_EQ(byType["broadleaf"].size(), 1u);
  ASSERT_EQ(byType["stag"].size(), 1u);
  EXPECT_EQ(byType.count("grass"), 0u) << "the undone scatter";
  EXPECT_LT(glm::length(byType["broadleaf"][0] - tree), 1.0f);
  EXPECT_LT(glm::length(byType["stag"][0] - stag), 1.0f);
  // The command line agrees.
  Exec info = run("info --json " + path("meadow.oescene"));
  ASSERT_EQ(info.code, 0) << info.out;
  EXPECT_NE(info.out.find("\"broadleaf\": 1"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("\"stag\": 1"), std::string::npos) << info.out;
  EXPECT_EQ(info.out.find("\"grass\""), std::string::npos) << info.out;

  // Reopened, the editor shows them: the tree and stag change the picture where they stand.
  r = run(editor(shotScript("reopened.png")));
  ASSERT_EQ(r.code, 0) << r.out;
  auto im = readPng(path("reopened.png")), was = readPng(path("before.png"));
  ASSERT_TRUE(im && was);
  ASSERT_EQ(im.value().width, kW);
  ASSERT_EQ(im.value().height, kH);
  // Share of pixels in a box around where a point appears that differ from the meadow before.
  auto changedNear = [&](glm::vec3 p, int half) {
    glm::vec4 c = camera_.viewProjection() * glm::vec4(p, 1.0f);
    int cx = int((c.x / c.w * 0.5f + 0.5f) * kW), cy = int((c.y / c.w * 0.5f + 0.5f) * kH), n = 0, all = 0;
    for (int y = std::max(0, cy - half); y < std::min(kH, cy + half); ++y)
      for (int x = std::max(0, cx - half); x < std::min(kW, cx + half); ++x, ++all) {
        size_t i = (size_t(y) * kW + size_t(x)) * size_t(im.value().channels);
        int d = 0;
        for (int k = 0; k < 3; ++k)
          d = std::max(d, std::abs(int(im.value().pixels[i + k]) - int(was.value().pixels[i + k])));
        n += d > 40;
      }
    return all ? double(n) / all : 0.0;
  };
  EXPECT_GT(changedNear(tree + glm::vec3(0, 3, 0), 12), 0.3) << "the tree is drawn where it stands";
  EXPECT_GT(changedNear(stag + glm::vec3(0, 1, 0), 8), 0.3) << "the stag is drawn where it stands";
  EXPECT_LT(changedNear({30, g, -20}, 12), 0.05) << "the meadow away from every edit is as it was";
}

TEST_F(EditorE2E, AutosaveWritesASiblingAndLeavesTheSceneFileAlone) {
  fs::create_directories(dir_ / "config" / "outdoor-editor");
  std::ofstream(dir_ / "config" / "outdoor-editor" / "settings.json") << R"({"autosaveSeconds": 1})";
  const float g = 16.5f;
  glm::vec3 hill(-20, g, -5);
  std::string script = std::string("{\"events\": [{\"wait\": 2}, {\"key\": \"1\"},") + click(pixelOf(hill)) +
                       "{\"key\": \"f5\", \"ctrl\": true}, {\"wait\": 150}, {\"quit\": true}]}";
  std::string before;
  {
    std::ifstream f(path("meadow.oescene"), std::ios::binary);
    before.assign(std::istreambuf_iterator<char>(f), {});
  }
  Exec r = run(editor(script));
  ASSERT_EQ(r.code, 0) << r.out;
  auto saved = loadScene(path("meadow.autosave.oescene"));
  ASSERT_TRUE(saved) << saved.error();
  EXPECT_GT(probeGround(*saved.value().world, hill.x, hill.z, g, 0.0f, 63.0f)->point.y, g + 1.0f);
  ASSERT_EQ(saved.value().settings.cameras.size(), 1u);
  EXPECT_EQ(saved.value().settings.cameras[0].name, "F5");
  std::ifstream f(path("meadow.oescene"), std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(f), {}), before)
      << "the scene file itself was not saved";
}

TEST_F(EditorE2E, PanelsAndTheBrushRingAreOnScreen) {
  glm::vec3 at(10, 16.5f, 0);
  std::string script = std::string("{\"events\": [{\"wait\": 3}, {\"cursor\": ") + pixelOf(at) +
                       "}, {\"wait\": 2}, {\"screenshot\": \"" + path("ring.png") +
                       "\"}, {\"cursor\": [900, 520]}, " + "{\"wait\": 2}, {\"screenshot\": \"" +
                       path("noring.png") + "\"}]}";
  Exec r = run(editor(script));
  ASSERT_EQ(r.code, 0) << r.out;
  auto ring = readPng(path("ring.png")), noRing = readPng(path("noring.png"));
  ASSERT_TRUE(ring && noRing);
  auto redNear = [&](const Image8& im, glm::vec2 c, float radius) {
    int n = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) {
        if (glm::length(glm::vec2(x, y) - c) > radius) continue;
        const uint8_t* p = &im.pixels[(size_t(y) * size_t(im.width) + size_t(x)) * size_t(im.channels)];
        n += p[0] > 150 && p[1] < 90 && p[2] < 90;
      }
    return n;
  };
  glm::vec4 c = camera_.viewProjection() * glm::vec4(at, 1.0f);
  glm::vec2 px((c.x / c.w * 0.5f + 0.5f) * kW, (c.y / c.w * 0.5f + 0.5f) * kH);
  EXPECT_GT(redNear(ring.value(), px, 60), 40) << "the brush ring under the cursor";
  EXPECT_LT(redNear(noRing.value(), px, 60), 5) << "no ring once the cursor left the terrain";
  // The tool panel (ImGui's dark window background) on the left, the status bar at the bottom.
  auto dark = [&](const Image8& im, int x0, int y0, int x1, int y1) {
    int n = 0, all = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x, ++all) {
        const uint8_t* p = &im.pixels[(size_t(y) * size_t(im.width) + size_t(x)) * size_t(im.channels)];
        n += p[0] < 90 && p[1] < 90 && p[2] < 100;
      }
    return double(n) / all;
  };
  EXPECT_GT(dark(ring.value(), 20, 250, 200, 400), 0.8) << "the tool panel";
  EXPECT_GT(dark(ring.value(), 0, kH - 20, kW, kH - 4), 0.6) << "the status bar";
}

// The model palette shows thumbnails rendered offscreen: green trees, bushes and grass where the
// panel is otherwise dark grey.
TEST_F(EditorE2E, TheModelPaletteShowsRenderedThumbnails) {
  std::string script =
      std::string("{\"events\": [{\"wait\": 2}, {\"cursor\": [900, 500]}, {\"key\": \"3\"},") +
      "{\"wait\": 3}, {\"screenshot\": \"" + path("place.png") + "\"}, {\"key\": \"1\"}, {\"wait\": 2}," +
      "{\"screenshot\": \"" + path("sculpt.png") + "\"}]}";
  Exec r = run(editor(script));
  ASSERT_EQ(r.code, 0) << r.out;
  auto place = readPng(path("place.png")), sculpt = readPng(path("sculpt.png"));
  ASSERT_TRUE(place && sculpt);
  auto green = [&](const Image8& im) {
    int n = 0;
    for (int y = 175; y < 460; ++y)
      for (int x = 20; x < 290; ++x) {
        const uint8_t* p = &im.pixels[(size_t(y) * size_t(im.width) + size_t(x)) * size_t(im.channels)];
        n += p[1] > 70 && p[1] > p[0] + 25 && p[1] > p[2] + 25;
      }
    return n;
  };
  EXPECT_GT(green(place.value()), 800) << "thumbnails of the trees and plants";
  EXPECT_LT(green(sculpt.value()), 100) << "no palette in sculpt mode";
}

// File > Import model: a model file in the scene's folder becomes a type, selected in Place mode;
// a click places it and the saved scene refers to the file by its relative path.
TEST_F(EditorE2E, AnImportedModelIsPlacedAndSaved) {
  fs::create_directories(dir_ / "models");
  std::ofstream(dir_ / "models" / "pyr.obj")
      << "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv 0 2 0\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n";
  glm::vec3 at(-8, 16.5f, 8);
  std::string script =
      std::string("{\"events\": [{\"wait\": 2}, {\"menu\": \"importModel\", \"path\": \"") +
      (dir_ / "models" / "pyr.obj").string() + "\"}, {\"wait\": 2}," + click(pixelOf(at)) +
      "{\"key\": \"s\", \"ctrl\": true}, {\"wait\": 1}, {\"waitTask\": true}, {\"quit\": true}]}";
  Exec r = run(editor(script));
  ASSERT_EQ(r.code, 0) << r.out;
  auto scene = loadScene(path("meadow.oescene"));
  ASSERT_TRUE(scene) << scene.error();
  auto type = scene.value().catalog.indexOf("pyr");
  ASSERT_TRUE(type);
  EXPECT_EQ(scene.value().catalog[*type].source.path, "models/pyr.obj");
  ASSERT_EQ(scene.value().instances.size(), 1u);
  EXPECT_EQ(scene.value().instances.all()[0].type, *type);
  EXPECT_LT(glm::length(scene.value().instances.all()[0].position - at), 1.0f);
}

// Generating, opening, saving and exporting run on a worker while the window keeps drawing, with
// a progress bar; a generation cancelled from the dialog and a file that fails to open leave the
// scene as it was.
TEST_F(EditorE2E, LongOperationsRunWhileTheWindowKeepsDrawing) {
  std::ofstream(path("garbage.oescene")) << "not a scene at all";
  std::string script =
      std::string("{\"events\": [{\"wait\": 2},") +
      R"({"menu": "new", "preset": "hills", "size": [512, 128, 384], "seed": 4},)" + "{\"screenshot\": \"" +
      path("during.png") + "\"}, {\"waitTask\": true}," +
      R"({"menu": "new", "preset": "default", "size": [1024, 128, 1024], "seed": 9}, {"menu": "cancelTask"},)" +
      R"({"waitTask": true},)" + "{\"menu\": \"open\", \"path\": \"" + path("garbage.oescene") +
      "\"}, {\"waitTask\": true}," + "{\"menu\": \"saveAs\", \"path\": \"" + path("big.oescene") +
      "\"}, {\"waitTask\": true}," + "{\"menu\": \"export\", \"path\": \"" + path("big.glb") +
      "\"}, {\"waitTask\": true}," + "{\"screenshot\": \"" + path("after.png") + "\"}, {\"quit\": true}]}";
  Exec r = run(editor(script));
  ASSERT_EQ(r.code, 0) << r.out;
  // Each task reported, with the frames drawn while it ran.
  auto framesOf = [&](const std::string& title) {
    size_t at = r.out.find("task \"" + title + "\" finished");
    if (at == std::string::npos) return -1;
    size_t comma = r.out.find(", ", at);
    return std::atoi(r.out.c_str() + comma + 2);
  };
  EXPECT_GE(framesOf("Generating a hills world"), 2) << r.out;
  EXPECT_GE(framesOf("Opening garbage.oescene"), 0) << r.out;
  EXPECT_NE(r.out.find("garbage.oescene: not a valid"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Generating a default world\" finished"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cancelled: the scene is as it was"), std::string::npos) << r.out;
  EXPECT_GE(framesOf("Saving big.oescene"), 0) << r.out;
  EXPECT_GE(framesOf("Exporting big.glb"), 0) << r.out;
  // The cancelled new scene and the failed open changed nothing: what was saved after them is
  // the first generated world.
  auto big = loadScene(path("big.oescene"));
  ASSERT_TRUE(big) << big.error();
  EXPECT_EQ(big.value().world->bounds().size(), IVec3(512, 128, 384));
  EXPECT_EQ(big.value().settings.generator, "hills");
  std::ifstream glb(path("big.glb"), std::ios::binary);
  char magic[4] = {};
  glb.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "glTF");
  // The progress dialog was on screen while generating (its bar, filled yellow and empty
  // dark blue, at the centre), and gone after.
  auto during = readPng(path("during.png")), after = readPng(path("after.png"));
  ASSERT_TRUE(during && after);
  auto barPixels = [&](const Image8& im) {
    int n = 0;
    for (int y = kH / 2 - 40; y < kH / 2 + 40; ++y)
      for (int x = kW / 2 - 150; x < kW / 2 + 150; ++x) {
        const uint8_t* p = &im.pixels[(size_t(y) * size_t(im.width) + size_t(x)) * size_t(im.channels)];
        bool frame = std::abs(p[0] - 45) < 12 && std::abs(p[1] - 64) < 12 && std::abs(p[2] - 96) < 12;
        bool fill = p[0] > 200 && p[1] > 150 && p[1] < 210 && p[2] < 40;
        n += frame || fill;
      }
    return n;
  };
  EXPECT_GT(barPixels(during.value()), 2000) << "the progress bar";
  EXPECT_LT(barPixels(after.value()), 200) << "no progress bar once done";
}

// A world 8 km across opens at once and streams its levels of detail (the window drawing while
// they are made); a hill sculpted 4 km from its centre is saved as the few chunks it touched.
TEST_F(EditorE2E, AWorldKilometresAcrossStreamsAndKeepsAnEditFarOut) {
  ASSERT_EQ(run("new " + path("large.oescene") + " --preset flat --size 8192,128,8192").code, 0);
  const float g = 32.5f;  // the flat preset's ground in a world 128 tall
  glm::vec3 eye(3000, 60, 3040), at(3000, g, 3000), hill(2995, g, 3005);
  Camera cam = Camera::lookAt(eye, at, 60.0f, float(kW) / float(kH));
  glm::vec4 c = cam.viewProjection() * glm::vec4(hill, 1.0f);
  std::string pixel = "[" + std::to_string((c.x / c.w * 0.5f + 0.5f) * kW) + ", " +
                      std::to_string((c.y / c.w * 0.5f + 0.5f) * kH) + "]";
  std::string script = "{\"events\": [{\"wait\": 1}, {\"screenshot\": \"" + path("first.png") +
                       "\"}, {\"waitStreamed\": true}, {\"wait\": 1}, {\"screenshot\": \"" +
                       path("streamed.png") + "\"}, {\"key\": \"1\"}," + click(pixel) +
                       "{\"key\": \"s\", \"ctrl\": true}, {\"wait\": 2}, " + "{\"quit\": true}]}";
  std::ofstream(path("input.json")) << script;
  auto t0 = std::chrono::steady_clock::now();
  Exec r =
      run("edit " + path("large.oescene") + " --validation --raster pipeline --size " + std::to_string(kW) +
          "x" + std::to_string(kH) + " --camera 3000,60,3040:3000,32.5,3000 --script " + path("input.json"));
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.code, 0) << r.out;
  std::printf("opened, streamed, sculpted and saved an 8 km world in %.1f s\n", seconds);

  // The nearest ground is drawn from the first frame on, and all of it once streamed: the
  // picture right of the tools panel is the meadow's green (the view looks down on it).
  auto greenShare = [&](const std::string& file) {
    auto im = readPng(path(file.c_str()));
    if (!im) return -1.0;
    int green = 0, all = 0;
    for (int y = 40; y < kH - 40; y += 8)
      for (int x = 320; x < kW; x += 8, ++all) {
        const uint8_t* p = &im.value().pixels[(size_t(y) * kW + size_t(x)) * size_t(im.value().channels)];
        green += p[1] > p[0] + 10 && p[1] > p[2] + 10;
      }
    return double(green) / all;
  };
  EXPECT_GT(greenShare("first.png"), 0.05);
  EXPECT_GT(greenShare("streamed.png"), 0.8);

  // Saved: the hill's chunks are stored, nothing else is, and the hill is there.
  auto scene = loadScene(path("large.oescene"), nullptr, WorldLoad::EditedOnly);
  ASSERT_TRUE(scene) << scene.error();
  const World& w = *scene.value().world;
  EXPECT_GT(w.editedChunkCount(), 0u);
  EXPECT_LT(w.editedChunkCount(), 40u);
  auto top = probeGround(w, hill.x, hill.z, g, 0.0f, 100.0f);
  ASSERT_TRUE(top);
  EXPECT_GT(top->point.y, g + 1.0f) << "the hill";
  EXPECT_LT(fs::file_size(path("large.oescene")), 1u << 20);
}

// Keys come from the settings (here paint mode on P and undo on Ctrl+U), and one drag of many
// stamps is one undo step.
TEST_F(EditorE2E, RemappedKeysAndADragUndoneInOneStep) {
  fs::create_directories(dir_ / "config" / "outdoor-editor");
  std::ofstream(dir_ / "config" / "outdoor-editor" / "settings.json")
      << R"({"keys": {"mode_paint": "P", "undo": "Ctrl+U"}})";
  const float g = 16.5f;
  glm::vec3 paint(0, g, -14);
  std::string drag = "{\"cursor\": " + pixelOf({-25, g, 5}) + "}, {\"wait\": 1}, {\"press\": \"left\"},";
  for (int i = 1; i <= 12; ++i) drag += "{\"cursor\": " + pixelOf({-25.0f + 4.0f * float(i), g, 5}) + "},";
  drag += "{\"release\": \"left\"}, {\"wait\": 1},";
  std::string script =
      std::string("{\"events\": [{\"wait\": 2}, {\"key\": \"p\"},") + click(pixelOf(paint)) +
      "{\"key\": \"1\"}," + drag + "{\"menu\": \"saveAs\", \"path\": \"" + path("dragged.oescene") +
      "\"}, {\"waitTask\": true}," +
      "{\"key\": \"u\", \"ctrl\": true}, {\"wait\": 1}, {\"menu\": \"saveAs\", \"path\": \"" +
      path("undone.oescene") + "\"}, {\"waitTask\": true}, {\"quit\": true}]}";
  Exec r = run(editor(script));
  ASSERT_EQ(r.code, 0) << r.out;
  auto dragged = loadScene(path("dragged.oescene")), undone = loadScene(path("undone.oescene"));
  ASSERT_TRUE(dragged && undone) << r.out;
  const World& d = *dragged.value().world;
  const World& u = *undone.value().world;
  EXPECT_EQ(u.get({0, 16, -14}).material, id(Material::Rock)) << "painted in the mode bound to P";
  for (float x = -21; x <= 19; x += 4) {  // a ridge along the drag, all gone with one undo
    EXPECT_GT(probeGround(d, x, 5, g, 0.0f, 63.0f)->point.y, g + 1.0f) << x;
    EXPECT_NEAR(probeGround(u, x, 5, g, 0.0f, 63.0f)->point.y, g, 0.3f) << x;
  }
}

TEST_F(EditorE2E, AutoRasterTimesBothPathsOnceAndKeepsTheChoice) {
  raster_ = "auto";
  const std::string quit = R"({"events": [{"wait": 2}, {"quit": true}]})";
  Exec first = run(editor(quit));
  ASSERT_EQ(first.code, 0) << first.out;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(first.out, m,
                        std::regex(R"(raster: auto chose (pipeline|compute) \(pipeline ([0-9.]+) ms, )"
                                   R"(compute ([0-9.]+) ms a frame on (.+)\))")))
      << first.out;
  std::string chosen = m[1], device = m[4];
  EXPECT_GT(std::stod(m[2]), 0.0);
  EXPECT_GT(std::stod(m[3]), 0.0);
  EXPECT_EQ(chosen, std::stod(m[2]) <= std::stod(m[3]) ? "pipeline" : "compute");
  auto settings = nlohmann::json::parse(std::ifstream(dir_ / "config" / "outdoor-editor" / "settings.json"));
  ASSERT_TRUE(settings["rasterByDevice"].contains(device)) << settings.dump();
  EXPECT_EQ(settings["rasterByDevice"][device], chosen);
  // The second start on the same device takes the stored choice without timing.
  Exec second = run(editor(quit));
  ASSERT_EQ(second.code, 0) << second.out;
  EXPECT_NE(second.out.find("raster: " + chosen + " (measured before on " + device + ")"), std::string::npos)
      << second.out;
  EXPECT_EQ(second.out.find("auto chose"), std::string::npos);
}

TEST(EditorNoDisplay, ExplainsAndPointsToTheHeadlessCommands) {
  std::string cmd = std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") + OE_EDITOR_EXE + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  int status = pclose(p);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(out.find("no display"), std::string::npos) << out;
  EXPECT_NE(out.find("render"), std::string::npos) << out;
}

}  // namespace
}  // namespace oe
