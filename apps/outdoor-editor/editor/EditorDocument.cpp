#include "editor/EditorDocument.h"

#include <filesystem>

#include "core/voxel/generators/Generator.h"

namespace oe::editor {

EditorDocument::EditorDocument(VoxelFileContents contents, std::string path)
    : contents_(std::move(contents)), path_(std::move(path)) {
  mesh_ = std::make_unique<TerrainMesh>(*contents_.world);  // meshed by the first remesh()
  contents_.world->markAllDirty();
  library_ = std::make_unique<ModelLibrary>(contents_.catalog,
                                            ModelLoadContext{std::filesystem::path(path_).parent_path()});
}

Result<std::unique_ptr<EditorDocument>> EditorDocument::create(const std::string& preset, IVec3 size,
                                                               uint32_t seed, Progress* progress) {
  Box b = presetBounds(preset, size);
  if (const char* why = validateWorldBounds(b); *why) return Error{why};
  std::string err;
  auto gen = makeGenerator(preset, seed, b, &err);
  if (!gen) return Error{err};
  auto world = std::make_unique<World>(b);
  generateWorld(*world, *gen, progress);
  if (progressCancelled(progress)) return Error{kCancelled};
  world->markAllUnsaved();
  std::unique_ptr<EditorDocument> d(
      new EditorDocument(VoxelFileContents(std::move(world), {preset, seed}), ""));
  d->meshedNotTaken_ = d->mesh_->update(d->world(), d->mesher_, progress);
  if (progressCancelled(progress)) return Error{kCancelled};
  return d;
}

Result<std::unique_ptr<EditorDocument>> EditorDocument::open(const std::string& path, Progress* progress) {
  auto r = loadAnyScene(path, progress);
  if (!r) return Error{r.error()};
  std::unique_ptr<EditorDocument> d(new EditorDocument(std::move(r.value()), path));
  d->meshedNotTaken_ = d->mesh_->update(d->world(), d->mesher_, progress);
  if (progressCancelled(progress)) return Error{kCancelled};
  return d;
}

std::string EditorDocument::autosaveOf(const std::string& scenePath) {
  std::filesystem::path p(scenePath);
  return (p.parent_path() / (p.stem().string() + ".autosave.oescene")).string();
}

bool EditorDocument::hasNewerAutosave(const std::string& scenePath) {
  namespace fs = std::filesystem;
  std::error_code ec, ec2;
  auto autosave = fs::last_write_time(autosaveOf(scenePath), ec), scene = fs::last_write_time(scenePath, ec2);
  return !ec && !ec2 && autosave > scene;
}

Result<std::unique_ptr<EditorDocument>> EditorDocument::recover(const std::string& autosave,
                                                                const std::string& scenePath,
                                                                Progress* progress) {
  auto d = open(autosave, progress);
  if (!d) return d;
  EditorDocument& doc = *d.value();
  doc.path_ = scenePath;
  doc.library_ = std::make_unique<ModelLibrary>(
      doc.contents_.catalog, ModelLoadContext{std::filesystem::path(scenePath).parent_path()});
  doc.world().markAllUnsaved();
  doc.instances().markAllUnsaved();
  doc.fullSave_ = true;
  doc.modified_ = true;
  return d;
}

Status EditorDocument::save(Progress* progress) {
  if (path_.empty()) return Error{"the scene has no file yet: use Save As"};
  SceneObjects objects{contents_.catalog, contents_.instances};
  Status s = saveAnyScene(path_, world(), contents_.meta,
                          fullSave_ ? SaveMode::Full : SaveMode::ChangedChunks, &objects, progress);
  if (s) modified_ = false, fullSave_ = false;
  return s;
}

Status EditorDocument::saveAs(const std::string& path, Progress* progress) {
  Status s = writeAs(path, progress);
  if (s) adoptPath(path);
  return s;
}

namespace {
bool usesFiles(const ModelSourceSpec& s) {
  if (s.kind == ModelSourceSpec::Kind::File) return true;
  for (const auto& p : s.parts)
    if (usesFiles(p.source)) return true;
  return false;
}
}  // namespace

Status EditorDocument::writeAs(const std::string& path, Progress* progress) {
  namespace fs = std::filesystem;
  // The scene's own model files are found relative to its folder: another folder would lose them.
  std::error_code ec;
  if (!path_.empty() && fs::absolute(fs::path(path).parent_path(), ec).lexically_normal() !=
                            fs::absolute(fs::path(path_).parent_path(), ec).lexically_normal()) {
    std::string names;
    for (const ModelType& t : contents_.catalog.types())
      if (usesFiles(t.source)) names += (names.empty() ? "" : ", ") + t.name;
    if (!names.empty())
      return Error{"the scene's own models (" + names + ") are files in " +
                   fs::path(path_).parent_path().string() +
                   ": save the scene in that folder, or copy the models beside the new file first"};
  }
  SceneObjects objects{contents_.catalog, contents_.instances};
  return saveAnyScene(path, world(), contents_.meta, SaveMode::Full, &objects, progress);
}

void EditorDocument::adoptPath(const std::string& path) {
  namespace fs = std::filesystem;
  // User models are found relative to the scene's folder: follow it.
  if (fs::path(path).parent_path() != fs::path(path_).parent_path())
    library_ =
        std::make_unique<ModelLibrary>(contents_.catalog, ModelLoadContext{fs::path(path).parent_path()});
  path_ = path;
  modified_ = false;
  fullSave_ = false;
}

Result<uint32_t> EditorDocument::importModel(const std::string& file) {
  namespace fs = std::filesystem;
  if (path_.empty())
    return Error{"save the scene first: it refers to model files by their path relative to its folder"};
  std::error_code ec;
  fs::path folder = fs::absolute(fs::path(path_).parent_path(), ec).lexically_normal();
  fs::path rel = fs::absolute(file, ec).lexically_normal().lexically_relative(folder);
  if (rel.empty() || *rel.begin() == "..")
    return Error{"'" + file + "' is outside the scene's folder (" + folder.string() +
                 "): copy the model and its textures there first"};
  std::string stem = fs::path(file).stem().string(), name = stem;
  for (int k = 2; contents_.catalog.find(name); ++k) name = stem + "_" + std::to_string(k);
  auto r = addUserModel(contents_.catalog, {folder}, rel.generic_string(), name);
  if (r) modified_ = true;
  return r;
}

Status EditorDocument::saveCopy(const std::string& path) {
  SceneObjects objects{contents_.catalog, contents_.instances};
  return saveScene(path, world(), contents_.meta, SaveMode::Copy, nullptr, &objects);
}

std::string EditorDocument::autosavePath(const std::string& configFolder) const {
  namespace fs = std::filesystem;
  if (path_.empty()) return (fs::path(configFolder) / "untitled.autosave.oescene").string();
  return autosaveOf(path_);
}

template <class F>
auto EditorDocument::timed(F&& f) {
  auto t0 = std::chrono::steady_clock::now();
  auto r = f();
  lastEditMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (r) modified_ = true;
  return r;
}

Result<SceneSculptResult> EditorDocument::sculpt(const BrushStroke& s) {
  return timed([&] { return sculptScene(refs(), s, strokeLabel(s.operation)); });
}
Result<uint32_t> EditorDocument::place(const PlaceParams& p) {
  return timed([&] { return placeModel(refs(), p); });
}
Result<size_t> EditorDocument::scatterModels(const ScatterParams& p) {
  return timed([&] { return scatter(refs(), p); });
}
Result<size_t> EditorDocument::erase(const EraseParams& p) {
  return timed([&] { return eraseInstances(refs(), p); });
}

bool EditorDocument::undo() {
  if (!undo_.canUndo()) return false;
  undoScene(refs());
  modified_ = true;
  return true;
}

bool EditorDocument::redo() {
  if (!undo_.canRedo()) return false;
  redoScene(refs());
  modified_ = true;
  return true;
}

void EditorDocument::beginStroke() {
  strokeMark_ = undo_.mark();
}

void EditorDocument::endStroke() {
  if (!strokeMark_) return;
  uint64_t stamps = undo_.mark() > *strokeMark_ ? undo_.mark() - *strokeMark_ : 0;
  if (stamps >= 2 && undo_.undoCount() > 0)
    undo_.mergeSince(*strokeMark_,
                     undo_.label(undo_.undoCount() - 1) + " (" + std::to_string(stamps) + " stamps)");
  strokeMark_.reset();
}

std::vector<ChunkCoord> EditorDocument::remesh(Progress* progress) {
  std::vector<ChunkCoord> out = mesh_->update(world(), mesher_, progress);
  if (!meshedNotTaken_.empty()) {
    out.insert(out.end(), meshedNotTaken_.begin(), meshedNotTaken_.end());
    meshedNotTaken_.clear();
  }
  return out;
}

}  // namespace oe::editor
