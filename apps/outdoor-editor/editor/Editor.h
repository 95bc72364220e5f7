#pragma once
// The editor without its window: the document, the camera, the tool in hand, the status line and
// the parts that act on them (file tasks, brush drags, history, autosave). The window feeds it
// input through EditorInput and draws what SceneView reports; tests drive it headless.
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include <glm/vec4.hpp>

#include "core/pick/TerrainPick.h"
#include "editor/AutosaveTimer.h"
#include "editor/BrushDrag.h"
#include "editor/Document.h"
#include "editor/EditorTools.h"
#include "editor/FileTasks.h"
#include "editor/FlyCamera.h"
#include "editor/History.h"
#include "editor/LogLine.h"
#include "editor/SceneView.h"
#include "editor/Settings.h"
#include "editor/TaskRunner.h"

namespace oe::editor {

// A newer autosave of the scene just opened (left by a crash), to offer to the user.
struct RecoveryOffer {
  std::string autosave, scene;
};

struct EditorHooks {
  LogLine log = printLine;
  FileTasks::GltfMaterials gltfMaterials;  // the terrain's materials for a glTF export (may be empty)
};

class Editor {
 public:
  Editor(Settings& settings, SceneView& view, std::unique_ptr<Document> doc, EditorHooks hooks = {});
  ~Editor() { tasks_.stop(); }  // a task still running uses the parts below
  Editor(const Editor&) = delete;
  Editor& operator=(const Editor&) = delete;

  Document& doc() { return *doc_; }
  FlyCamera& camera() { return *camera_; }
  Settings& settings() { return settings_; }
  TaskRunner& tasks() { return tasks_; }
  FileTasks& files() { return files_; }
  BrushDrag& drag() { return drag_; }
  History& history() { return history_; }
  SceneView& sceneView() { return view_; }

  ToolSettings tool;
  std::string status;
  std::optional<TerrainHit> hover;  // the terrain under the cursor

  // Makes `doc` the document edited: a new camera over it, the view told, a newer autosave offered.
  void adopt(std::unique_ptr<Document> doc);
  // Remeshes what edits changed and tells the view (SceneSession::publishChanges).
  void syncScene();
  // Call every frame: a streamed document makes the levels of detail the camera needs (nearest
  // first, on a worker thread: the frame does not wait for them) and tells the view what the
  // last batch made. aspect: the picture's width / height.
  void streamTerrain(float aspect);
  bool refuseWhileBusy() { return tasks_.refuse(); }
  // Starts a long operation; a drag it cuts short (say by Ctrl+S) stays one undo step.
  bool startTask(std::string title, BackgroundTask::Work work, bool cancellable = false);
  void markEdited() { autosave_.edited(); }
  // Call every frame: writes the autosave copy when it is due.
  void autosave(AutosaveTimer::Clock::time_point now);
  // Call every frame: takes a finished task. True when the window should close now (a save asked
  // for by "save and quit" succeeded).
  bool pollTask();
  // Saves, then quits once the save succeeded. False when the scene has no file yet: the user must
  // choose one first (the status says so).
  bool saveThenQuit();
  std::optional<RecoveryOffer> takeRecoveryOffer();
  void log(const std::string& line) { log_(line); }

 private:
  Settings& settings_;
  SceneView& view_;
  LogLine log_;
  std::unique_ptr<Document> doc_;
  std::unique_ptr<FlyCamera> camera_;
  TaskRunner tasks_;
  FileTasks files_;
  BrushDrag drag_;
  History history_;
  AutosaveTimer autosave_;
  bool quitAfterTask_ = false;
  std::optional<RecoveryOffer> recovery_;
  std::optional<Camera> streamedFrom_;             // the camera of the last streamTerrain
  glm::vec4 preparedAt_{0.0f, 0.0f, 0.0f, -1.0f};  // the last prepareEdit: centre, radius
};

}  // namespace oe::editor
