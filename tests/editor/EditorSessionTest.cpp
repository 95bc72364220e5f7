// The scene session as the editor uses it, headless: strokes as one undo step, progress while
// generating and saving, a failed open that changes nothing, model import, input scripts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/GltfExport.h"
#include "core/session/SceneSession.h"
#include "editor/InputScript.h"

namespace oe::editor {
namespace {

namespace fs = std::filesystem;

BrushStroke hillAt(float x, float z) {
  BrushStroke s = *brushPreset("sphere-smooth");
  s.centre = {x, 16.0f, z};
  s.radius = 5.0f;
  return s;
}

TEST(EditorSession, ADragOfManyStampsIsOneUndoStep) {
  auto d = SceneSession::create("flat", {96, 64, 96}, 1);
  ASSERT_TRUE(d) << d.error();
  SceneSession& doc = *d.value();
  uint64_t flat = doc.world().contentHash();
  ASSERT_TRUE(doc.sculpt(hillAt(-30, -30)));  // a click before: its own step
  uint64_t beforeDrag = doc.world().contentHash();
  doc.beginStroke();
  for (int i = 0; i < 8; ++i) ASSERT_TRUE(doc.sculpt(hillAt(float(i) * 1.5f, 0)));
  doc.endStroke();
  uint64_t afterDrag = doc.world().contentHash();
  ASSERT_EQ(doc.undoStack().size(), 2u);
  EXPECT_EQ(doc.undoStack().label(1), "sculpt (8 stamps)");
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.world().contentHash(), beforeDrag);
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.world().contentHash(), flat);
  ASSERT_TRUE(doc.redo());
  ASSERT_TRUE(doc.redo());
  EXPECT_EQ(doc.world().contentHash(), afterDrag);
  // A click is a stroke of one stamp: its label stays as it was.
  doc.beginStroke();
  ASSERT_TRUE(doc.sculpt(hillAt(20, 20)));
  doc.endStroke();
  EXPECT_EQ(doc.undoStack().label(2), "sculpt");
}

// The History panel names a drag by what it did: a paint drag is "paint", not "sculpt".
TEST(EditorSession, StepsAreNamedByTheirOperation) {
  auto d = SceneSession::create("flat", {64, 64, 64}, 1);
  ASSERT_TRUE(d) << d.error();
  SceneSession& doc = *d.value();
  doc.beginStroke();
  for (int i = 0; i < 9; ++i) {
    BrushStroke s = hillAt(float(i), 0);
    s.operation = Operation::Paint;
    s.material = 3;
    ASSERT_TRUE(doc.sculpt(s));
  }
  doc.endStroke();
  BrushStroke noise = hillAt(0, 10);
  noise.operation = Operation::Noise;
  ASSERT_TRUE(doc.sculpt(noise));
  ASSERT_EQ(doc.undoStack().size(), 2u);
  EXPECT_EQ(doc.undoStack().label(0), "paint (9 stamps)");
  EXPECT_EQ(doc.undoStack().label(1), "noise");
}

TEST(EditorSession, GeneratingAndSavingReportProgressAndMeshEverything) {
  Progress p;
  auto d = SceneSession::create("hills", {128, 64, 128}, 3, &p);
  ASSERT_TRUE(d) << d.error();
  EXPECT_EQ(p.stage(), "Meshing");
  EXPECT_FLOAT_EQ(p.fraction(), 1.0f);
  SceneSession& doc = *d.value();
  // Meshed while it was made: the first publish hands every chunk to the renderer, once.
  struct Counter final : SceneChangeSink {
    size_t chunks = 0;
    void chunksChanged(const World&, const TerrainMesh&, std::span<const ChunkCoord> c) override {
      chunks += c.size();
    }
    void instancesChanged(const InstanceSet&, ModelLibrary&, const std::set<uint32_t>&) override {}
  } counter;
  EXPECT_EQ(doc.publishChanges(counter).chunks, doc.world().chunkCount());
  EXPECT_EQ(doc.publishChanges(counter).chunks, 0u);
  EXPECT_EQ(counter.chunks, doc.world().chunkCount());
  EXPECT_GT(doc.mesh().triangleCount(), 1000u);
  fs::path file = fs::temp_directory_path() / ("oe-doc-" + std::to_string(::getpid()) + ".oescene");
  Progress s;
  ASSERT_TRUE(doc.saveAs(file.string(), &s));
  EXPECT_EQ(s.stage(), "Saving chunks");
  EXPECT_FLOAT_EQ(s.fraction(), 1.0f);
  Progress o;
  auto back = SceneSession::open(file.string(), &o);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back.value()->world().contentHash(), doc.world().contentHash());
  fs::remove(file);
}

TEST(EditorSession, CancelledGeneratingOpeningAndExportingMakeNothing) {
  Progress stop;
  stop.cancel();
  auto made = SceneSession::create("hills", {256, 64, 256}, 3, &stop);
  ASSERT_FALSE(made);
  EXPECT_EQ(made.error(), kCancelled);
  auto d = SceneSession::create("hills", {128, 64, 128}, 3);
  ASSERT_TRUE(d);
  fs::path file = fs::temp_directory_path() / ("oe-doc-cancel-" + std::to_string(::getpid()) + ".oescene");
  Progress saving;
  saving.cancel();  // saving ignores it: a save is never left half done
  ASSERT_TRUE(d.value()->saveAs(file.string(), &saving));
  auto opened = SceneSession::open(file.string(), &stop);
  ASSERT_FALSE(opened);
  EXPECT_EQ(opened.error(), kCancelled);
  EXPECT_TRUE(SceneSession::open(file.string()));
  GltfOptions o;
  o.progress = &stop;
  fs::path glb = file;
  glb.replace_extension(".glb");
  Status s = exportGltf(glb.string(), d.value()->world(), d.value()->mesh(), o);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error(), kCancelled);
  EXPECT_FALSE(fs::exists(glb));
  fs::remove(file);
}

TEST(EditorSession, OpeningADamagedFileFailsWithAMessage) {
  fs::path file = fs::temp_directory_path() / ("oe-doc-bad-" + std::to_string(::getpid()) + ".oescene");
  std::ofstream(file) << "SQLite format 3 and then nothing a database would hold";
  auto d = SceneSession::open(file.string());
  EXPECT_FALSE(d);
  EXPECT_NE(d.error().find(file.string()), std::string::npos) << d.error();
  fs::remove(file);
}

TEST(EditorSession, ImportsAUsersModelFromTheScenesFolderOnly) {
  fs::path dir = fs::temp_directory_path() / ("oe-doc-import-" + std::to_string(::getpid()));
  fs::create_directories(dir / "models");
  const char* obj = "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv 0 2 0\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n";
  std::ofstream(dir / "models" / "pyr.obj") << obj;
  std::ofstream(dir.parent_path() / "outside-pyr.obj") << obj;
  std::ofstream(dir / "models" / "broken.glb") << "glTF but not";
  auto d = SceneSession::create("flat", {64, 64, 64}, 1);
  ASSERT_TRUE(d);
  SceneSession& doc = *d.value();
  size_t types = doc.catalog().size();
  auto untitled = doc.importModel((dir / "models" / "pyr.obj").string());
  ASSERT_FALSE(untitled);
  EXPECT_NE(untitled.error().find("save the scene first"), std::string::npos);
  ASSERT_TRUE(doc.saveAs((dir / "s.oescene").string()));
  auto outside = doc.importModel((dir.parent_path() / "outside-pyr.obj").string());
  ASSERT_FALSE(outside);
  EXPECT_NE(outside.error().find("outside the scene's folder"), std::string::npos) << outside.error();
  EXPECT_FALSE(doc.importModel((dir / "models" / "broken.glb").string()));
  EXPECT_FALSE(doc.importModel((dir / "models" / "missing.obj").string()));
  EXPECT_EQ(doc.catalog().size(), types);
  EXPECT_FALSE(doc.modified());
  auto a = doc.importModel((dir / "models" / "pyr.obj").string());
  ASSERT_TRUE(a) << a.error();
  auto b = doc.importModel((dir / "models" / "pyr.obj").string());
  ASSERT_TRUE(b) << b.error();
  EXPECT_EQ(doc.catalog()[a.value()].name, "pyr");
  EXPECT_EQ(doc.catalog()[b.value()].name, "pyr_2");
  EXPECT_EQ(doc.catalog()[a.value()].source.path, "models/pyr.obj");
  EXPECT_TRUE(doc.modified());
  EXPECT_TRUE(doc.library().model(a.value()));
  // Its files stay where they are: saving the scene into another folder would lose them.
  fs::create_directories(dir / "elsewhere");
  Status away = doc.saveAs((dir / "elsewhere" / "s.oescene").string());
  ASSERT_FALSE(away);
  EXPECT_NE(away.error().find("pyr, pyr_2"), std::string::npos) << away.error();
  EXPECT_FALSE(fs::exists(dir / "elsewhere" / "s.oescene"));
  EXPECT_TRUE(doc.saveAs((dir / "copy.oescene").string()));
  fs::remove_all(dir);
  fs::remove(dir.parent_path() / "outside-pyr.obj");
}

TEST(InputScript, MenuEventsAreCheckedWhenTheScriptIsRead) {
  EXPECT_TRUE(InputScript::parse(R"({"events": [{"menu": "new", "preset": "hills", "size": [64, 64, 64],
      "seed": 3}, {"waitTask": true}, {"menu": "saveAs", "path": "x.oescene"}, {"menu": "save"}]})"));
  EXPECT_FALSE(InputScript::parse(R"({"events": [{"menu": "format-disk"}]})"));
  EXPECT_FALSE(InputScript::parse(R"({"events": [{"menu": "open"}]})"));  // needs a path
  EXPECT_FALSE(InputScript::parse(R"({"events": [{"menu": "new", "size": [64, 64]}]})"));
  EXPECT_FALSE(InputScript::parse(R"({"events": [{"menu": "new", "seed": -1}]})"));
  EXPECT_FALSE(InputScript::parse(R"({"events": [{"key": "z", "ctrl": "yes"}]})"));
  EXPECT_FALSE(InputScript::parse(R"({"events": [{"hold": "w", "frames": "many"}]})"));
}

TEST(InputScript, WaitTaskHoldsTheScriptWhileAnOperationRuns) {
  auto s = InputScript::parse(R"({"events": [{"menu": "save"}, {"waitTask": true}, {"quit": true}]})");
  ASSERT_TRUE(s);
  InputScript script = std::move(s.value());
  bool busy = false, quit = false;
  int menus = 0;
  ScriptHandlers h;
  h.command = [&](const Command& c, const CommandArgs&) {
    EXPECT_STREQ(c.id, "save");
    ++menus, busy = true;
  };
  h.busy = [&] { return busy; };
  h.quit = [&] { quit = true; };
  script.step(h);  // the menu item; then a frame passes
  script.step(h);
  for (int i = 0; i < 5; ++i) script.step(h);
  EXPECT_EQ(menus, 1);
  EXPECT_FALSE(quit);  // still busy
  busy = false;
  script.step(h);
  EXPECT_TRUE(quit);
}

}  // namespace
}  // namespace oe::editor
