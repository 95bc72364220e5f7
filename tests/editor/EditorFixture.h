#pragma once
// A headless editor on a flat 128 x 64 x 128 meadow (ground at y = 16.5), seen from the camera the
// window tests use, with a SceneView and an EditorUi that record what they are told.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "core/scene/GroundProbe.h"
#include "editor/Commands.h"
#include "editor/Editor.h"
#include "editor/EditorInput.h"
#include "editor/EditorUi.h"

namespace oe::editor::testing {

struct RecordingView final : SceneView {
  int replaced = 0, chunkUpdates = 0, catalogChanges = 0;
  void sceneReplaced() override { ++replaced; }
  void chunksChanged(const World&, const TerrainMesh&, std::span<const ChunkCoord> c) override {
    chunkUpdates += int(!c.empty());
  }
  void instancesChanged(const InstanceSet&, ModelLibrary&, const std::set<uint32_t>&) override {}
  void catalogChanged() override { ++catalogChanges; }
};

struct RecordingUi final : EditorUi {
  std::vector<FileQuestion> asked;
  int newScene = 0, quits = 0;
  void askForFile(FileQuestion q) override { asked.push_back(q); }
  void askNewScene() override { ++newScene; }
  void quit() override { ++quits; }
};

inline constexpr float kGround = 16.5f;
inline constexpr int kW = 960, kH = 540;

class EditorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto d = Document::create("flat", {128, 64, 128}, 1);
    ASSERT_TRUE(d) << d.error();
    EditorHooks hooks;
    hooks.log = [this](const std::string& l) { log.push_back(l); };
    editor = std::make_unique<Editor>(settings, view, std::move(d.value()), hooks);
    camera = Camera::lookAt({0, 45, 50}, {0, 16, 0}, 60.0f, float(kW) / float(kH));
    editor->camera().camera() = camera;
    ctx = std::make_unique<CommandContext>(CommandContext{*editor, ui});
    input = std::make_unique<EditorInput>(*ctx);
    input->setViewport({kW, kH, {1.0f, 1.0f}});
  }
  // The window pixel where a point appears.
  glm::vec2 pixelOf(glm::vec3 p) const {
    glm::vec4 c = camera.viewProjection() * glm::vec4(p, 1.0f);
    return {(c.x / c.w * 0.5f + 0.5f) * kW, (c.y / c.w * 0.5f + 0.5f) * kH};
  }
  void moveTo(glm::vec3 p, int mods = 0) { input->onCursor(pixelOf(p), mods); }
  void press(int mods = 0) { input->onButton(MouseButton::Left, KeyAction::Press, mods); }
  void release(int mods = 0) { input->onButton(MouseButton::Left, KeyAction::Release, mods); }
  void click(glm::vec3 p, int mods = 0) {
    moveTo(p, mods);
    press(mods);
    release(mods);
  }
  void key(Key k, int mods = 0) {
    input->onKey(k, KeyAction::Press, mods);
    input->onKey(k, KeyAction::Release, mods);
  }
  const UndoStack& history() { return editor->doc().undoStack(); }
  float groundAt(float x, float z) {
    auto g = probeGround(editor->doc().world(), x, z, kGround, 0.0f, 63.0f);
    return g ? g->point.y : -1.0f;
  }
  // Waits for the task running and takes its result, as the frame loop does.
  void finishTask() {
    while (editor->tasks().busy() && !editor->tasks().current()->done())
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    editor->pollTask();
  }

  Settings settings;
  RecordingView view;
  RecordingUi ui;
  std::vector<std::string> log;
  std::unique_ptr<Editor> editor;
  std::unique_ptr<CommandContext> ctx;
  std::unique_ptr<EditorInput> input;
  Camera camera;
};

}  // namespace oe::editor::testing
