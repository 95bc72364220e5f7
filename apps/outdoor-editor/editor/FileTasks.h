#pragma once
// The File menu's operations. Opening, creating, recovering, saving, exporting and importing a
// heightmap run as background tasks while the window keeps drawing; their results are taken on
// the window's thread. A new document is built off that thread and replaces the current one only
// once it is ready (and not at all if it fails).
#include <functional>
#include <memory>
#include <string>

#include "core/io/GltfExport.h"
#include "editor/BackgroundTask.h"
#include "editor/Document.h"

namespace oe::editor {

class Editor;

class FileTasks {
 public:
  // Adds the terrain's materials to a glTF export (they come from the renderer's textures).
  using GltfMaterials = std::function<void(GltfOptions&)>;
  FileTasks(Editor& editor, GltfMaterials materials) : editor_(editor), materials_(std::move(materials)) {}

  void save();  // to the document's own file, which it must have
  void saveAs(const std::string& path);
  void open(const std::string& path);
  // An autosave's edits become the document of `scenePath`, unsaved until the user saves.
  void recover(const std::string& autosave, const std::string& scenePath);
  void newScene(const std::string& preset, IVec3 size, uint32_t seed);
  void exportGltf(const std::string& path);
  // How exportGltf writes the placed models: EXT_mesh_gpu_instancing (one mesh per type, read by
  // three.js, Blender 4 and Unity glTFast) or one node per model (for Godot 4 and Blender 3,
  // which ignore the extension and would show one model per type).
  bool exportInstanced = true;
  // A heightmap PNG becomes a new scene saved beside it (NAME.oescene, or NAME-2.oescene and so
  // on where that exists: an import never replaces a scene), then opened.
  void importHeightmap(const std::string& path);
  // A user's model becomes a type of the scene's catalog, selected for placing (not a task).
  void importModel(const std::string& path);

 private:
  using Opened = Result<std::unique_ptr<Document>>;
  // Runs `make` as a cancellable task whose document, once made, replaces the current one.
  void replaceDocument(std::string title, std::function<Opened(Progress&)> make);
  BackgroundTask::Finish adoptWhenDone(Opened r);
  Editor& editor_;
  GltfMaterials materials_;
};

}  // namespace oe::editor
