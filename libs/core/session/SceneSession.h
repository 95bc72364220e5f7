#pragma once
// The one way a scene is edited: the editor's tools, the command line's `apply` and the tests all
// drive a SceneSession. It owns a Scene, its terrain mesh, its model library and its undo history,
// knows the file it came from, and reports what changed to a SceneChangeSink. No window, no GPU.
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/edit/BrushStroke.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/TerrainMesh.h"
#include "core/pick/TerrainPick.h"
#include "core/scene/GroundProbe.h"
#include "core/scene/ModelLibrary.h"
#include "core/scene/Placement.h"
#include "core/scene/Resnap.h"
#include "core/scene/Scene.h"
#include "core/scene/UndoStack.h"
#include "core/session/SceneChanges.h"
#include "core/session/StreamedTerrain.h"
#include "core/util/Progress.h"

namespace oe {

class SceneSession {
 public:
  // A new scene from a generator preset (default, flat, hills, planet), meshed.
  static Result<std::unique_ptr<SceneSession>> create(const std::string& preset, IVec3 size, uint32_t seed,
                                                      Progress* progress = nullptr);
  // The built-in default scene (scene/DefaultScene.h): the default preset furnished with models.
  static Result<std::unique_ptr<SceneSession>> builtInDefault(Progress* progress = nullptr);
  // A scene file (.oescene or .oevox), meshed; on failure nothing is changed and the error says why.
  static Result<std::unique_ptr<SceneSession>> open(const std::string& path, Progress* progress = nullptr);
  // A scene made elsewhere (an imported heightmap, a recovered autosave), meshed and modified: the
  // next save writes all of it to `path` (may be empty).
  static Result<std::unique_ptr<SceneSession>> adopt(Scene scene, std::string path,
                                                     Progress* progress = nullptr);

  // After a crash: the autosave beside a scene file (NAME.autosave.oescene), whether one newer
  // than the file is there, and that autosave opened as the session of `scenePath` (empty: a new
  // scene), modified, so that the next save writes all of it to the scene file.
  static std::string autosaveOf(const std::string& scenePath);
  static bool hasNewerAutosave(const std::string& scenePath);
  static Result<std::unique_ptr<SceneSession>> recover(const std::string& autosave,
                                                       const std::string& scenePath,
                                                       Progress* progress = nullptr);

  // Saves to the file it came from (only what changed) / to a new file (all of it).
  Status save(Progress* progress = nullptr);
  Status saveAs(const std::string& path, Progress* progress = nullptr);
  // saveAs in two halves: writing (safe on a worker while the window reads the session) and
  // then, on the window's thread, taking the new path.
  Status writeAs(const std::string& path, Progress* progress = nullptr);
  // Why the scene cannot be saved as `path` (empty: it can): its own model files lie in its
  // folder and are referred to relative to it, so another folder would lose them.
  std::string whyNotSaveAs(const std::string& path) const;
  void adoptPath(const std::string& path);
  // Writes a full copy to `path` (an autosave): the scene's own file and unsaved state stay.
  Status saveCopy(const std::string& path);
  // Where autosaves go: beside the scene file, or in the config folder for a new scene.
  std::string autosavePath(const std::string& configFolder) const;

  // A world too large to generate whole (validateWholeWorld) is streamed: its chunks are made
  // where edits need them and it is drawn and picked in levels of detail (stream). Such a session
  // has no full-detail mesh (mesh() must not be called) and cannot be exported whole.
  bool streamed() const { return streamed_ != nullptr; }
  const StreamedTerrain* streamedTerrain() const { return streamed_.get(); }
  // A streamed world's levels of detail are made with these settings from now on; the meshes made
  // go (a sink must then be cleared; streamedTerrain()->levels() is a new terrain). For tools and
  // tests that want other levels than the editor's.
  void setLodSettings(const LodSettings& settings);
  // Streamed sessions: makes the levels' meshes for a view, nearest first, for at most
  // view.budgetMs, and tells `sink` what changed (levelsChanged). Whole sessions: nothing.
  void stream(const StreamView& view, SceneChangeSink& sink);
  // Streamed sessions: a pick that hit a coarse level, moved onto the full-detail surface along
  // the ray from eye (nullopt: no surface found there). Whole sessions: the hit itself.
  std::optional<TerrainHit> refine(const TerrainHit& hit, glm::vec3 eye);
  // The ground in the column of `at`, between `below` under and `above` over it (probeGround), with
  // a streamed world's chunks there made first.
  std::optional<GroundHit> groundNear(glm::vec3 at, float below, float above);
  // In a streamed world, makes the chunks an edit of this reach around centre reads resident now,
  // so that the edit, when it comes, finds them made (the editor calls it while a brush hovers).
  // Nothing for a whole world, or for values no edit accepts.
  void prepareEdit(glm::vec3 centre, float radius);

  const Scene& scene() const { return scene_; }
  World& world() { return *scene_.world; }
  const World& world() const { return *scene_.world; }
  TerrainMesh& mesh() { return *mesh_; }
  const Catalog& catalog() const { return scene_.catalog; }
  InstanceSet& instances() { return scene_.instances; }
  const InstanceSet& instances() const { return scene_.instances; }
  const UndoStack& undoStack() const { return undo_; }
  ModelLibrary& library() { return *library_; }
  const std::string& path() const { return path_; }
  bool modified() const { return modified_; }
  const SceneSettings& settings() const { return scene_.settings; }
  // Scene settings (sun, camera bookmarks): changing them marks the scene modified.
  SceneSettings& editSettings() {
    modified_ = true;
    return scene_.settings;
  }

  // Adds a user's model file (glTF, GLB, OBJ, FBX, ...) as a new model type, named `name` or,
  // if empty, after the file. The file must lie in the scene's folder, which the scene refers to it
  // from, so a new scene must be saved first. A missing, damaged or unsupported file changes
  // nothing. Not an undo step.
  Result<uint32_t> importModel(const std::string& file, const std::string& name = "");

  // Edits: each is one undo step (bad parameters change nothing and say why). A stroke's label
  // defaults to its operation's name (strokeLabel).
  Result<SceneSculptResult> sculpt(const BrushStroke& stroke, std::string label = "");
  Result<uint32_t> place(const PlaceParams& p);
  Result<size_t> scatterModels(const ScatterParams& p);
  Result<size_t> erase(const EraseParams& p);
  bool undo();
  bool redo();
  // A brush drag: every edit between these two is one undo step.
  void beginStroke();
  void endStroke();

  // The terrain under a ray, on the surface as it is now (dirty chunks are remeshed first; they
  // are still reported by the next publishChanges).
  std::optional<TerrainHit> pick(const Ray& ray);
  // The terrain under a ray on the mesh as last published (what is drawn), changing nothing: safe
  // while a worker reads the session (a save or an export).
  std::optional<TerrainHit> pickAsDrawn(const Ray& ray) const;
  // Remeshes the chunks edits made dirty and tells `sink` which chunks and model types changed
  // since the last call. The first call reports everything: every chunk meshed when the session
  // was made and every type with instances.
  PublishedChanges publishChanges(SceneChangeSink& sink, Progress* progress = nullptr);
  double lastEditMilliseconds() const { return lastEditMs_; }

 private:
  SceneSession(Scene scene, std::string path);
  static Result<std::unique_ptr<SceneSession>> meshed(std::unique_ptr<SceneSession> s, Progress* progress);
  void followFolder(const std::string& path);
  // The remeshing half of publishChanges: the chunks changed since last asked.
  std::vector<ChunkCoord> remesh(Progress* progress);
  template <class F>
  auto timed(F&& f);
  SceneRefs refs() { return {world(), instances(), scene_.catalog, undo_}; }
  Status startStreaming();
  // Streamed sessions: makes the chunks of the columns within `reach` of p (x, z) resident.
  void residentAround(glm::vec3 p, float reach);

  Scene scene_;
  std::unique_ptr<TerrainMesh> mesh_;     // whole sessions
  std::unique_ptr<Generator> generator_;  // streamed sessions
  std::unique_ptr<StreamedTerrain> streamed_;
  std::unique_ptr<ModelLibrary> library_;
  UndoStack undo_;
  MarchingCubes mesher_;
  std::string path_;
  std::vector<ChunkCoord> meshedNotTaken_;
  std::optional<uint64_t> strokeMark_;
  std::atomic<bool> modified_{false};  // read by the window while a save runs on a worker
  bool fullSave_ = false;              // the file does not hold the rest (a recovered autosave)
  double lastEditMs_ = 0.0;
  bool published_ = false;  // publishChanges has run once
};

}  // namespace oe
