#include "editor/Editor.h"

#include <algorithm>
#include <filesystem>

#include <glm/geometric.hpp>

#include "core/pick/Frustum.h"
#include "core/scene/StartCamera.h"

namespace oe::editor {
Editor::Editor(Settings& settings, SceneView& view, std::unique_ptr<Document> doc, EditorHooks hooks)
    : settings_(settings),
      view_(view),
      log_(std::move(hooks.log)),
      tasks_(status, log_),
      files_(*this, std::move(hooks.gltfMaterials)),
      drag_(*this),
      history_(*this),
      autosave_(AutosaveTimer::Clock::now()) {
  adopt(std::move(doc));
}

void Editor::adopt(std::unique_ptr<Document> d) {
  view_.sceneReplaced();
  doc_ = std::move(d);
  hover.reset();
  streamedFrom_.reset();
  camera_ = std::make_unique<FlyCamera>(startCamera(doc_->scene(), 60.0f, 16.0f / 9.0f));
  if (doc_->streamed()) {  // kilometres across: the view reaches the far side of the world
    glm::vec3 size(doc_->world().bounds().size());
    camera_->camera().farPlane = std::max(camera_->camera().farPlane, 1.5f * glm::length(size));
  }
  camera_->speed = settings_.cameraSpeed;
  const std::string& path = doc_->path();
  status = path.empty() ? "new scene" : "opened " + path;
  if (!path.empty()) settings_.addRecent(path);
  // A crash left edits in the autosave: offer them (a recovered document is modified already).
  if (!path.empty() && !doc_->modified() && Document::hasNewerAutosave(path)) {
    recovery_ = RecoveryOffer{Document::autosaveOf(path), path};
    log_("offering to recover " + recovery_->autosave);
  }
  syncScene();
}

void Editor::syncScene() {
  for (uint32_t t : doc_->publishChanges(view_).types)
    if (!doc_->library().model(t)) status = "model not drawn: " + doc_->library().error(t);
}

void Editor::streamTerrain(float aspect) {
  if (!doc_->streamed()) return;
  // The ground under a brush is made ready before the click, so the stroke itself stays quick.
  // Far away (coarse levels) the hover is refined at the click instead.
  if (hover && hover->level <= 2 && (tool.mode == Mode::Sculpt || tool.mode == Mode::Paint)) {
    glm::vec4 at(hover->position, toolRadius(tool) + float(2 << hover->level));
    if (at != preparedAt_) doc_->prepareEdit(glm::vec3(at), at.w);  // not every frame of a still hover
    preparedAt_ = at;
  }
  Camera cam = camera_->camera();
  cam.aspect = aspect;
  bool still = streamedFrom_ && streamedFrom_->position == cam.position && streamedFrom_->yaw == cam.yaw &&
               streamedFrom_->pitch == cam.pitch && streamedFrom_->aspect == cam.aspect;
  streamedFrom_ = cam;
  if (still && doc_->streamedTerrain()->settled()) return;  // nothing new to make or select
  Frustum view(cam.viewProjection());
  StreamView v{cam.position, [view](glm::vec3 lo, glm::vec3 hi) { return view.intersectsBox(lo, hi); }};
  v.background = true;
  doc_->stream(v, view_);
}

bool Editor::startTask(std::string title, BackgroundTask::Work work, bool cancellable) {
  if (tasks_.refuse()) return false;
  drag_.cut();
  return tasks_.start(std::move(title), std::move(work), cancellable);
}

void Editor::autosave(AutosaveTimer::Clock::time_point now) {
  if (tasks_.busy() || !autosave_.due(now, settings_.autosaveSeconds, doc_->modified())) return;
  namespace fs = std::filesystem;
  std::string path = doc_->autosavePath(fs::path(Settings::path()).parent_path().string());
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  Status s = doc_->saveCopy(path);
  status = s ? "autosaved " + path : "autosave failed: " + s.error();
  if (s) autosave_.saved();
}

bool Editor::pollTask() {
  if (!tasks_.poll() || !quitAfterTask_) return false;
  quitAfterTask_ = false;
  return !doc_->modified();
}

bool Editor::saveThenQuit() {
  if (doc_->path().empty()) {
    status = "choose where to save the scene, then quit";
    return false;
  }
  files_.save();
  quitAfterTask_ = tasks_.busy();  // only if the save started
  return true;
}

std::optional<RecoveryOffer> Editor::takeRecoveryOffer() {
  return std::exchange(recovery_, std::nullopt);
}

}  // namespace oe::editor
