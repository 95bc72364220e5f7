// The editor driven by real X input (the tool panel covers the window's left third, so the
// terrain is clicked right of it): xdotool moves the pointer, clicks, drags, scrolls and types
// through the X server (XTEST), so every event goes through X, GLFW's callbacks, the GUI's capture
// of the mouse and keyboard and then the editor's tools, as a user's would. Each test checks what
// changed: the voxels and models of the saved scene, the History entries the editor reports on
// stdout, the files written. The validation layer is on: any message fails the exit code.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <signal.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <glm/geometric.hpp>

#include "core/io/SceneFile.h"
#include "core/pick/Camera.h"
#include "core/scene/GroundProbe.h"
#include "core/voxel/Materials.h"

namespace oe {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr int kW = 960, kH = 540;
constexpr float kGround = 16.5f;  // the flat meadow's height

std::string shell(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  pclose(p);
  return out;
}

std::string readText(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

class RealInput : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(std::system("command -v xdotool >/dev/null"), 0)
        << "xdotool is missing (scripts/install-deps.sh)";
    dir_ = fs::temp_directory_path() / ("oe-x-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    setenv("XDG_CONFIG_HOME", (dir_ / "config").c_str(), 1);
    std::string made =
        shell(std::string(OE_EDITOR_EXE) + " new " + scene() + " --preset flat --size 128,64,128");
    ASSERT_TRUE(fs::exists(scene())) << made;
    original_ = loadScene(scene()).value().world->contentHash();
    camera_ = Camera::lookAt({0, 45, 50}, {0, 16, 0}, 60.0f, float(kW) / float(kH));
  }
  void TearDown() override {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (!getenv("OE_KEEP")) fs::remove_all(dir_);
  }
  std::string scene() const { return (dir_ / "meadow.oescene").string(); }
  std::string log() const { return readText(dir_ / "editor.log"); }

  // Starts the editor on the meadow (working folder: the test's) and waits for its window.
  void launch() {
    pid_ = fork();
    if (pid_ == 0) {
      if (chdir(dir_.c_str()) != 0) _exit(126);
      int fd = open((dir_ / "editor.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 1);
      dup2(fd, 2);
      // The graphics pipeline, as the pictures compared here were made with it.
      execl(OE_EDITOR_EXE, "outdoor-editor", "edit", scene().c_str(), "--validation", "--raster", "pipeline",
            "--size", (std::to_string(kW) + "x" + std::to_string(kH)).c_str(), "--camera", "0,45,50:0,16,0",
            static_cast<char*>(nullptr));
      _exit(127);
    }
    ASSERT_GT(pid_, 0);
    window_ = shell("timeout 60 xdotool search --sync --onlyvisible --pid " + std::to_string(pid_) +
                    " --name 'Outdoor Editor' | head -1");
    window_.erase(window_.find_last_not_of("\n") + 1);
    ASSERT_FALSE(window_.empty()) << log();
    std::this_thread::sleep_for(3s);  // the first frames (shader compilation on lavapipe)
  }
  void xdo(const std::string& args, std::chrono::milliseconds settle = 300ms) {
    shell("xdotool " + args);
    std::this_thread::sleep_for(settle);
  }
  void moveTo(int x, int y) {
    xdo("mousemove --window " + window_ + " " + std::to_string(x) + " " + std::to_string(y));
  }
  void moveTo(glm::vec3 p) {
    glm::vec2 s = pixelOf(p);
    moveTo(int(s.x), int(s.y));
  }
  void click(glm::vec3 p, const std::string& modifier = "") {
    moveTo(p);
    if (!modifier.empty()) xdo("keydown " + modifier, 100ms);
    xdo("click 1");
    if (!modifier.empty()) xdo("keyup " + modifier, 100ms);
  }
  // Button down at `from`, the pointer moved in `steps` to `to`, button up.
  void drag(glm::vec3 from, glm::vec3 to, int steps) {
    moveTo(from);
    xdo("mousedown 1");
    for (int i = 1; i <= steps; ++i) moveTo(from + (to - from) * (float(i) / float(steps)));
    xdo("mouseup 1");
  }
  // Held for 300 ms as a person would: the GUI (Dear ImGui 1.86) reads keys once a frame and
  // misses a press and release that fall within one frame, which `xdotool key` sends (and frames
  // of a busy lavapipe can take 100 ms and more).
  void key(const std::string& combo) {
    xdo("keydown " + combo, 300ms);
    xdo("keyup " + combo, 400ms);
  }
  // Ctrl+S, then waits for the editor to report the save done (the n-th of this run).
  void save(int n = 1) {
    key("ctrl+s");
    ASSERT_TRUE(waitForLog("task \"Saving meadow.oescene\" finished", n)) << log();
  }
  bool waitForLog(const std::string& what, int times = 1, std::chrono::seconds limit = 30s) {
    for (auto t0 = std::chrono::steady_clock::now(); std::chrono::steady_clock::now() - t0 < limit;) {
      std::string l = log();
      int n = 0;
      for (size_t at = l.find(what); at != std::string::npos; at = l.find(what, at + 1)) ++n;
      if (n >= times) return true;
      std::this_thread::sleep_for(200ms);
    }
    return false;
  }
  // Waits for the editor to exit; returns its exit code (-1: it had to be killed).
  int waitForExit(std::chrono::seconds limit = 30s) {
    int status = 0;
    for (auto t0 = std::chrono::steady_clock::now(); std::chrono::steady_clock::now() - t0 < limit;) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(200ms);
    }
    return -1;
  }
  bool running() { return waitpid(pid_, nullptr, WNOHANG) == 0; }
  // Ctrl+Q on a saved scene: the editor closes at once, validation-clean.
  void quit() {
    key("ctrl+q");
    EXPECT_EQ(waitForExit(), 0) << log();
  }
  std::vector<std::string> history() const {
    std::vector<std::string> out;
    std::istringstream in(log());
    for (std::string line; std::getline(in, line);)
      if (line.rfind("history: ", 0) == 0) out.push_back(line.substr(9));
    return out;
  }
  glm::vec2 pixelOf(glm::vec3 p) const {
    glm::vec4 c = camera_.viewProjection() * glm::vec4(p, 1.0f);
    return {(c.x / c.w * 0.5f + 0.5f) * kW, (c.y / c.w * 0.5f + 0.5f) * kH};
  }
  Scene saved() {
    auto r = loadScene(scene());
    EXPECT_TRUE(r) << r.error();
    return r ? std::move(r.value()) : Scene{};
  }
  static float top(const World& w, float x, float z) {
    auto g = probeGround(w, x, z, kGround, 0.0f, 63.0f);
    return g ? g->point.y : -1.0f;
  }
  static std::map<std::string, std::vector<glm::vec3>> modelsByType(const Scene& c) {
    std::map<std::string, std::vector<glm::vec3>> out;
    for (const Instance& i : c.instances.all()) out[c.catalog[i.type].name].push_back(i.position);
    return out;
  }

  fs::path dir_;
  Camera camera_;
  pid_t pid_ = -1;
  std::string window_;
  uint64_t original_ = 0;
};

TEST_F(RealInput, AClickSculptsCtrlSSavesCtrlQQuits) {
  launch();
  glm::vec3 hill(-20, kGround, -5);
  key("1");
  click(hill);
  save();
  EXPECT_GT(top(*saved().world, hill.x, hill.z), kGround + 1.0f) << "the hill sculpted by the click";
  EXPECT_EQ(history(), std::vector<std::string>{"sculpt"});
  quit();
}

TEST_F(RealInput, ADragSculptsARidgeAsOneHistoryEntry) {
  launch();
  key("1");
  drag({-8, kGround, 5}, {32, kGround, 5}, 12);
  save();
  auto s = saved();
  for (float x = -4; x <= 28; x += 8)
    EXPECT_GT(top(*s.world, x, 5), kGround + 1.0f) << "the ridge at x = " << x;
  EXPECT_NEAR(top(*s.world, 10, -20), kGround, 0.3f) << "nothing away from the drag";
  auto h = history();
  ASSERT_EQ(h.size(), 1u) << log();
  EXPECT_EQ(h[0].rfind("sculpt (", 0), 0u) << h[0];
  quit();
}

TEST_F(RealInput, APaintDragPaintsRockAndIsListedAsPaint) {
  launch();
  key("2");  // Paint: rock by default
  drag({-6, kGround, -10}, {30, kGround, -10}, 10);
  save();
  auto s = saved();
  // The top voxels along the drag turn to rock (a soft brush leaves some grass between: the
  // material is one per voxel); none away from it.
  auto rockShare = [&](int z0, int z1) {
    int rock = 0, all = 0;
    for (int z = z0; z <= z1; ++z)
      for (int x = -2; x <= 26; ++x, ++all) rock += s.world->get({x, 16, z}).material == id(Material::Rock);
    return double(rock) / all;
  };
  EXPECT_GT(rockShare(-11, -9), 0.3) << "painted along the drag";
  EXPECT_EQ(rockShare(18, 22), 0.0) << "not painted away from the drag";
  EXPECT_EQ(s.world->contentHash() == original_, false);
  auto h = history();
  ASSERT_EQ(h.size(), 1u) << log();
  EXPECT_EQ(h[0].rfind("paint (", 0), 0u) << "a paint drag is named as one: " << h[0];
  quit();
}

TEST_F(RealInput, PlaceModelsThenShiftClickErasesOne) {
  launch();
  glm::vec3 a(-10, kGround, 5), b(12, kGround, 8);
  key("3");  // Place: the first model type
  click(a);
  click(b);
  click(a, "shift");  // Shift erases the selected type under the ring
  save();
  auto models = modelsByType(saved());
  ASSERT_EQ(models.size(), 1u) << log();
  const auto& kept = models.begin()->second;
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_LT(glm::length(kept[0] - b), 1.0f) << "the model at b stays; the one at a was erased";
  EXPECT_EQ(history().size(), 3u) << log();
  quit();
}

TEST_F(RealInput, ScrollingGrowsTheBrush) {
  launch();
  glm::vec3 small(-6, kGround, -5), large(26, kGround, -5);
  key("1");
  click(small);
  moveTo(large);
  for (int i = 0; i < 6; ++i) xdo("click 4", 100ms);  // wheel up: radius x 1.1 each
  click(large);
  save();
  auto s = saved();
  auto raisedArea = [&](glm::vec3 c) {
    int n = 0;
    for (int dz = -20; dz <= 20; ++dz)
      for (int dx = -20; dx <= 20; ++dx)
        n += top(*s.world, c.x + float(dx), c.z + float(dz)) > kGround + 0.25f;
    return n;
  };
  int a = raisedArea(small), b = raisedArea(large);
  EXPECT_GT(a, 10);
  EXPECT_GT(double(b), 1.6 * double(a))
      << "radius x 1.77 should give about 3x the area: " << a << " -> " << b;
  quit();
}

TEST_F(RealInput, CtrlZUndoesAndCtrlYRedoes) {
  launch();
  glm::vec3 hill(0, kGround, -5);
  key("1");
  click(hill);
  key("ctrl+z");
  save(1);
  EXPECT_EQ(saved().world->contentHash(), original_) << "undone: the meadow as it was";
  key("ctrl+y");
  save(2);
  EXPECT_GT(top(*saved().world, hill.x, hill.z), kGround + 1.0f) << "redone";
  EXPECT_EQ(history(), (std::vector<std::string>{"sculpt", "undone sculpt", "redone sculpt"}));
  quit();
}

// File > Save As through the menu and its dialog: a typed name, OK clicked. Saving as a file
// that exists asks first: Escape keeps the file, Enter replaces it.
TEST_F(RealInput, SaveAsFromTheMenuWithATypedNameAsksBeforeReplacing) {
  launch();
  glm::vec3 first(0, kGround, -5), second(20, kGround, 8);
  key("1");
  click(first);
  auto saveAs = [&](const std::string& name, bool enter = false) {
    moveTo(20, 10);  // the File menu
    xdo("click 1");
    moveTo(40, 101);  // its Save As... item
    xdo("click 1");
    moveTo(300, 387);  // the dialog's name field
    xdo("click 1");
    key("ctrl+a");
    xdo("type --delay 20 " + name);
    if (enter) return key("Return");  // OK by the keyboard
    moveTo(238, 410);                 // OK
    xdo("click 1");
  };
  saveAs("copy.oescene");
  ASSERT_TRUE(waitForLog("task \"Saving copy.oescene\" finished")) << log();
  auto copy = loadScene((dir_ / "copy.oescene").string());
  ASSERT_TRUE(copy) << copy.error();
  EXPECT_GT(top(*copy.value().world, first.x, first.z), kGround + 1.0f) << "the copy holds the edit";
  EXPECT_EQ(saved().world->contentHash(), original_) << "the scene it came from is untouched";
  click(second);
  saveAs("meadow.oescene");  // exists: the editor asks
  std::this_thread::sleep_for(1s);
  EXPECT_FALSE(waitForLog("task \"Saving meadow.oescene\" finished", 1, 2s)) << "saved without asking";
  key("Escape");
  EXPECT_EQ(saved().world->contentHash(), original_) << "Escape keeps the file";
  saveAs("meadow.oescene", true);  // the Enter that confirms the name must not also replace
  EXPECT_FALSE(waitForLog("task \"Saving meadow.oescene\" finished", 1, 2s))
      << "Enter replaced without asking";
  key("Escape");
  EXPECT_EQ(saved().world->contentHash(), original_);
  saveAs("meadow.oescene");
  key("Return");
  ASSERT_TRUE(waitForLog("task \"Saving meadow.oescene\" finished")) << log();
  auto s = saved();
  EXPECT_GT(top(*s.world, first.x, first.z), kGround + 1.0f);
  EXPECT_GT(top(*s.world, second.x, second.z), kGround + 1.0f);
  quit();
}

// Ctrl+Q with unsaved edits asks; Escape cancels (the editor stays), Enter saves and quits.
TEST_F(RealInput, QuittingWithUnsavedEditsAsksFirst) {
  launch();
  glm::vec3 hill(10, kGround, -5);
  key("1");
  click(hill);
  key("ctrl+q");
  std::this_thread::sleep_for(1s);
  ASSERT_TRUE(running()) << "quit without asking: " << log();
  key("Escape");
  std::this_thread::sleep_for(1s);
  ASSERT_TRUE(running()) << "Escape should cancel the quit";
  EXPECT_EQ(saved().world->contentHash(), original_);
  key("ctrl+q");
  key("Return");
  EXPECT_EQ(waitForExit(), 0) << log();
  EXPECT_GT(top(*saved().world, hill.x, hill.z), kGround + 1.0f) << "Save in the prompt saved the edit";
}

// An editor killed with unsaved edits leaves its autosave; reopening the scene offers it (here
// ignored, then taken from File > Recover), and the recovered edits save into the scene file.
TEST_F(RealInput, AnEditorKilledAfterAnAutosaveIsRecovered) {
  fs::create_directories(dir_ / "config" / "outdoor-editor");
  std::ofstream(dir_ / "config" / "outdoor-editor" / "settings.json") << R"({"autosaveSeconds": 1})";
  launch();
  glm::vec3 hill(8, kGround, -5);
  key("1");
  click(hill);
  std::string autosave = (dir_ / "meadow.autosave.oescene").string();
  bool written = false;
  for (int i = 0; i < 100 && !written; ++i) {
    std::this_thread::sleep_for(200ms);
    auto a = loadScene(autosave);
    written = a && top(*a.value().world, hill.x, hill.z) > kGround + 1.0f;
  }
  ASSERT_TRUE(written) << "no autosave with the hill: " << log();
  kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  pid_ = -1;
  EXPECT_EQ(saved().world->contentHash(), original_) << "the kill lost the edit from the scene file";

  launch();
  ASSERT_TRUE(waitForLog("offering to recover " + autosave)) << log();
  key("Escape");  // Ignore: then File > Recover lists it
  moveTo(20, 10);
  xdo("click 1");
  moveTo(40, 118);  // Recover, whose submenu opens to the right
  moveTo(250, 119);
  xdo("click 1");  // meadow.autosave.oescene
  key("Return");   // the same question again: Recover
  ASSERT_TRUE(waitForLog("task \"Recovering meadow.autosave.oescene\" finished")) << log();
  save();
  EXPECT_GT(top(*saved().world, hill.x, hill.z), kGround + 1.0f) << "the recovered edit, saved";
  quit();
  // Opened again, nothing is offered: the scene file is newer than its autosave now.
  launch();
  key("ctrl+q");
  EXPECT_EQ(waitForExit(), 0) << log();
  EXPECT_EQ(log().find("offering to recover"), std::string::npos) << log();
}

}  // namespace
}  // namespace oe
