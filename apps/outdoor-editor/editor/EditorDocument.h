#pragma once
// The scene being edited: terrain, meshes, placed models, catalog, undo history and where it is
// saved. No window and no GPU: the editor's tools call it, tests drive it headless.
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "core/edit/BrushStroke.h"
#include "core/io/SceneFile.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/TerrainMesh.h"
#include "core/scene/ModelLibrary.h"
#include "core/scene/Placement.h"
#include "core/scene/Resnap.h"

namespace oe::editor {

class EditorDocument {
 public:
  // A new scene from a generator preset (default, flat, hills, planet), meshed.
  static Result<std::unique_ptr<EditorDocument>> create(const std::string& preset, IVec3 size, uint32_t seed,
                                                        Progress* progress = nullptr);
  // A scene file, meshed; on failure nothing is changed and the error says why.
  static Result<std::unique_ptr<EditorDocument>> open(const std::string& path, Progress* progress = nullptr);

  // After a crash: the autosave beside a scene file (NAME.autosave.oescene), whether one newer
  // than the file is there, and that autosave opened as the document of `scenePath` (empty: a new
  // scene), modified, so that the next save writes all of it to the scene file.
  static std::string autosaveOf(const std::string& scenePath);
  static bool hasNewerAutosave(const std::string& scenePath);
  static Result<std::unique_ptr<EditorDocument>> recover(const std::string& autosave,
                                                         const std::string& scenePath,
                                                         Progress* progress = nullptr);

  // Saves to the file it came from (only what changed) / to a new file (all of it).
  Status save(Progress* progress = nullptr);
  Status saveAs(const std::string& path, Progress* progress = nullptr);
  // saveAs in two halves: writing (safe on a worker while the window reads the document) and
  // then, on the window's thread, taking the new path.
  Status writeAs(const std::string& path, Progress* progress = nullptr);
  void adoptPath(const std::string& path);

  World& world() { return *contents_.world; }
  TerrainMesh& mesh() { return *mesh_; }
  const Catalog& catalog() const { return contents_.catalog; }
  InstanceSet& instances() { return contents_.instances; }
  UndoStack& undoStack() { return undo_; }
  ModelLibrary& library() { return *library_; }
  SceneRefs refs() { return {world(), instances(), contents_.catalog, undo_}; }
  const std::string& path() const { return path_; }
  bool modified() const { return modified_; }
  const VoxelFileMeta& meta() const { return contents_.meta; }
  // Scene settings (sun, camera bookmarks): changing them marks the scene modified.
  VoxelFileMeta& editMeta() {
    modified_ = true;
    return contents_.meta;
  }
  // Writes a full copy to `path` (an autosave): the scene's own file and unsaved state stay.
  Status saveCopy(const std::string& path);
  // Where autosaves go: beside the scene file, or in the config folder for a new scene.
  std::string autosavePath(const std::string& configFolder) const;

  // Adds a user's model file (glTF, GLB, OBJ, FBX, ...) as a new model type named after it. The
  // file must lie in the scene's folder, which the scene refers to it from, so a new scene must be
  // saved first. A missing, damaged or unsupported file changes nothing. Not an undo step.
  Result<uint32_t> importModel(const std::string& file);

  // Edits: each is one undo step (bad parameters change nothing and say why).
  Result<SceneSculptResult> sculpt(const BrushStroke& stroke);
  Result<uint32_t> place(const PlaceParams& p);
  Result<size_t> scatterModels(const ScatterParams& p);
  Result<size_t> erase(const EraseParams& p);
  bool undo();
  bool redo();
  // A brush drag: every edit between these two is one undo step.
  void beginStroke();
  void endStroke();

  // Remeshes the chunks edits made dirty; returns them (for the renderer), with those meshed
  // when the document was made and not yet returned.
  std::vector<ChunkCoord> remesh(Progress* progress = nullptr);
  double lastEditMilliseconds() const { return lastEditMs_; }

 private:
  explicit EditorDocument(VoxelFileContents contents, std::string path);
  template <class F>
  auto timed(F&& f);
  VoxelFileContents contents_;
  std::unique_ptr<TerrainMesh> mesh_;
  std::unique_ptr<ModelLibrary> library_;
  UndoStack undo_;
  MarchingCubes mesher_;
  std::string path_;
  std::vector<ChunkCoord> meshedNotTaken_;
  std::optional<uint64_t> strokeMark_;
  std::atomic<bool> modified_{false};  // read by the window while a save runs on a worker
  bool fullSave_ = false;              // the file does not hold the rest (a recovered autosave)
  double lastEditMs_ = 0.0;
};

}  // namespace oe::editor
